! SPDX-License-Identifier: MIT
! examples/fortran/elfric_binding.f90's elfric_engine_options against the C struct (ctest capi.fortran_options):
! its size, the defaults elfric_engine_options_default writes, and full_stack_merge read by the C API
! where Fortran wrote it (a bad value refused, force_relative accepted and part of the state's tag).
program fortran_options
  use, intrinsic :: iso_c_binding
  use elfric_binding
  implicit none
  type(elfric_engine_options), target :: options
  type(c_ptr) :: pair = c_null_ptr, law = c_null_ptr, least = c_null_ptr, relative = c_null_ptr
  type(elfric_pair_constants) :: constants
  type(elfric_contact) :: c
  real(c_double), allocatable :: state(:)
  integer(c_size_t) :: bytes
  integer :: k

  if (c_sizeof(options) /= 16) error stop "elfric_engine_options: not the 16 bytes of the C struct"
  options%merge_tolerance = -1d0
  options%track_dissipation = -1
  options%full_stack_merge = -1
  call elfric_engine_options_default(options)
  if (options%merge_tolerance /= 0d0 .or. options%track_dissipation /= 1 .or. &
      options%full_stack_merge /= ELFRIC_MERGE_LEAST_BOUND) error stop "elfric_engine_options_default: not {0, 1, 0}"

  call check(elfric_pair_equal(210d9, 0.3d0, pair), "pair")
  call check(elfric_pair_get(pair, constants), "pair constants")
  call check(elfric_law_create("hertz"//c_null_char, "R=0.005"//c_null_char, pair, law), "law")
  call check(elfric_engine_create(law, 0.3d0, constants%compliance_ratio, c_loc(options), least), "least_bound engine")
  options%full_stack_merge = 2
  if (elfric_engine_create(law, 0.3d0, constants%compliance_ratio, c_loc(options), relative) /= ELFRIC_INVALID_ARGUMENT) &
    error stop "full_stack_merge = 2 accepted"
  options%full_stack_merge = ELFRIC_MERGE_FORCE_RELATIVE
  call check(elfric_engine_create(law, 0.3d0, constants%compliance_ratio, c_loc(options), relative), "force_relative engine")
  if (elfric_vector_state_size(relative, 16_c_int) /= 0) error stop "a vector state for a force_relative engine"

  bytes = elfric_state_size(relative, 4_c_int)
  allocate (state(bytes / 8))
  call check(elfric_state_init(relative, 4_c_int, state, bytes), "state")
  if (elfric_state_check(least, state) /= ELFRIC_BAD_STATE) error stop "a force_relative block accepted by least_bound"
  do k = 1, 12  ! a full capacity-4 stack: the rule merges
    call check(elfric_step_force(relative, state, 1d0 + k, 0.1d0 * sin(1d0 * k), c_null_ptr), "force step")
  end do
  call check(elfric_contact_get(relative, state, c), "contact")
  if (c%bands /= 4) error stop "the capacity-4 stack is not full"
  print '(a, es24.16)', "Fx after 12 force_relative steps: ", c%tangential_force

  deallocate (state)
  call elfric_engine_destroy(relative)
  call elfric_engine_destroy(least)
  call elfric_law_destroy(law)
  call elfric_pair_destroy(pair)
  print '(a)', "fortran options: ok"
end program
