! SPDX-License-Identifier: MIT
! Fortran 2008 interfaces to the part of elfric's C API (capi/elfric.h) the examples use, through iso_c_binding.
module elfric_binding
  use, intrinsic :: iso_c_binding
  implicit none
  integer(c_int), parameter :: ELFRIC_OK = 0, ELFRIC_INVALID_ARGUMENT = 1, ELFRIC_BAD_STATE = 3, ELFRIC_UNSUPPORTED = 4
  ! elfric_merge_rule: which pair a full fixed-capacity block merges (force_relative: for impacts)
  integer(c_int), parameter :: ELFRIC_MERGE_LEAST_BOUND = 0, ELFRIC_MERGE_FORCE_RELATIVE = 1

  ! capi/elfric.h's elfric_engine_options, field for field: fill it with elfric_engine_options_default,
  ! then pass c_loc of it (a target) to elfric_engine_create.
  type, bind(c) :: elfric_engine_options
    real(c_double) :: merge_tolerance
    integer(c_int) :: track_dissipation
    integer(c_int) :: full_stack_merge
  end type

  type, bind(c) :: elfric_pair_constants
    real(c_double) :: effective_modulus, effective_shear_modulus, compliance_ratio
    real(c_double) :: dundurs_alpha, dundurs_beta, lateral_compliance
  end type

  type, bind(c) :: elfric_contact
    real(c_double) :: lambda, xi, normal_force, tangential_force, dissipation, error_bound
    real(c_double) :: stick_level, stick_radius, contact_radius
    integer(c_int) :: slip_direction, bands
    real(c_double) :: dfx_dxi_forward, dfx_dxi_backward, dfx_dzeta_loading, dfx_dzeta_unloading
  end type

  ! Two tangential components (capi/elfric.h, docs/c_api.md "Two tangential components").
  type, bind(c) :: elfric_vector_step_result
    integer(c_int) :: regime
    real(c_double) :: sliding_x, sliding_y
  end type

  type, bind(c) :: elfric_vector_contact
    real(c_double) :: lambda, xi_x, xi_y, normal_force, tangential_force_x, tangential_force_y, dissipation
    integer(c_int) :: bands
  end type

  interface
    function elfric_last_error() bind(c) result(message)
      import :: c_ptr
      type(c_ptr) :: message
    end function
    function elfric_pair_equal(e, nu, pair) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      real(c_double), value :: e, nu
      type(c_ptr) :: pair
      integer(c_int) :: status
    end function
    function elfric_pair_get(pair, constants) bind(c) result(status)
      import :: c_int, c_ptr, elfric_pair_constants
      type(c_ptr), value :: pair
      type(elfric_pair_constants) :: constants
      integer(c_int) :: status
    end function
    subroutine elfric_pair_destroy(pair) bind(c)
      import :: c_ptr
      type(c_ptr), value :: pair
    end subroutine
    function elfric_law_create(name, parameters, pair, law) bind(c) result(status)
      import :: c_char, c_int, c_ptr
      character(kind=c_char), dimension(*) :: name, parameters
      type(c_ptr), value :: pair
      type(c_ptr) :: law
      integer(c_int) :: status
    end function
    function elfric_law_force(law, lambda, fz) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: law
      real(c_double), value :: lambda
      real(c_double) :: fz
      integer(c_int) :: status
    end function
    function elfric_law_contact_radius(law, lambda, a) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: law
      real(c_double), value :: lambda
      real(c_double) :: a
      integer(c_int) :: status
    end function
    subroutine elfric_law_destroy(law) bind(c)
      import :: c_ptr
      type(c_ptr), value :: law
    end subroutine
    subroutine elfric_engine_options_default(options) bind(c)
      import :: elfric_engine_options
      type(elfric_engine_options) :: options
    end subroutine
    ! options: c_null_ptr (the defaults) or c_loc of an elfric_engine_options
    function elfric_engine_create(law, f, kappa, options, engine) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: law, options
      real(c_double), value :: f, kappa
      type(c_ptr) :: engine
      integer(c_int) :: status
    end function
    subroutine elfric_engine_destroy(engine) bind(c)
      import :: c_ptr
      type(c_ptr), value :: engine
    end subroutine
    function elfric_state_size(engine, capacity) bind(c) result(bytes)
      import :: c_int, c_ptr, c_size_t
      type(c_ptr), value :: engine
      integer(c_int), value :: capacity
      integer(c_size_t) :: bytes
    end function
    function elfric_state_init(engine, capacity, state, bytes) bind(c) result(status)
      import :: c_double, c_int, c_ptr, c_size_t
      type(c_ptr), value :: engine
      integer(c_int), value :: capacity
      real(c_double), dimension(*) :: state
      integer(c_size_t), value :: bytes
      integer(c_int) :: status
    end function
    function elfric_state_check(engine, state) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      integer(c_int) :: status
    end function
    function elfric_step_force(engine, state, fz, fx, result) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine, result
      real(c_double), dimension(*) :: state
      real(c_double), value :: fz, fx
      integer(c_int) :: status
    end function
    function elfric_contact_get(engine, state, contact) bind(c) result(status)
      import :: c_double, c_int, c_ptr, elfric_contact
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      type(elfric_contact) :: contact
      integer(c_int) :: status
    end function
    function elfric_vector_state_size(engine, capacity) bind(c) result(bytes)
      import :: c_int, c_ptr, c_size_t
      type(c_ptr), value :: engine
      integer(c_int), value :: capacity
      integer(c_size_t) :: bytes
    end function
    function elfric_vector_state_init(engine, capacity, state, bytes) bind(c) result(status)
      import :: c_double, c_int, c_ptr, c_size_t
      type(c_ptr), value :: engine
      integer(c_int), value :: capacity
      real(c_double), dimension(*) :: state
      integer(c_size_t), value :: bytes
      integer(c_int) :: status
    end function
    function elfric_vector_state_check(engine, state) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      integer(c_int) :: status
    end function
    ! result: c_null_ptr, or c_loc of an elfric_vector_step_result
    function elfric_vector_step(engine, state, zeta, xi_x, xi_y, result) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine, result
      real(c_double), dimension(*) :: state
      real(c_double), value :: zeta, xi_x, xi_y
      integer(c_int) :: status
    end function
    function elfric_vector_contact_get(engine, state, contact) bind(c) result(status)
      import :: c_double, c_int, c_ptr, elfric_vector_contact
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      type(elfric_vector_contact) :: contact
      integer(c_int) :: status
    end function
    function elfric_vector_twist(engine, state, angle) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      real(c_double), value :: angle
      integer(c_int) :: status
    end function
    ! from, to: the rows t1, t2, n of each frame, t1 in elements 1-3 (C's row-major 3 x 3)
    function elfric_vector_tilt(engine, state, from, to) bind(c) result(status)
      import :: c_double, c_int, c_ptr
      type(c_ptr), value :: engine
      real(c_double), dimension(*) :: state
      real(c_double), dimension(9) :: from, to
      integer(c_int) :: status
    end function
    ! Strides in bytes (0: packed). fx, fy must be arrays here (the C API also takes NULL).
    function elfric_vector_step_batch(engine, n, states, state_stride, zeta, zeta_stride, xi_x, xi_x_stride, &
                                      xi_y, xi_y_stride, fx, fx_stride, fy, fy_stride, done) bind(c) result(status)
      import :: c_double, c_int, c_ptr, c_size_t
      type(c_ptr), value :: engine
      integer(c_size_t), value :: n, state_stride, zeta_stride, xi_x_stride, xi_y_stride, fx_stride, fy_stride
      real(c_double), dimension(*) :: states, zeta, xi_x, xi_y, fx, fy
      integer(c_size_t) :: done
      integer(c_int) :: status
    end function
  end interface

contains

  !> Stops with the library's message when a call failed.
  subroutine check(status, what)
    integer(c_int), intent(in) :: status
    character(*), intent(in) :: what
    character(kind=c_char), pointer :: text(:)
    integer :: n
    if (status == ELFRIC_OK) return
    call c_f_pointer(elfric_last_error(), text, [4096])
    n = 0
    do while (text(n + 1) /= c_null_char)
      n = n + 1
    end do
    write (0, '(a, ": ", *(a))') what, text(1:n)
    error stop 1
  end subroutine

end module
