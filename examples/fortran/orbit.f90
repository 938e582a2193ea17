! SPDX-License-Identifier: MIT
! Two tangential components from Fortran 2008 (docs/c_api.md, "Two tangential components"): two equal
! steel spheres (Hertz, R = 5 mm), f = 0.3, loaded to zeta = 2 um, then xi driven twice round a circle
! of radius 0.2 um through the origin; then the pair twists, the normal tilts, and a batch steps two
! fresh contacts. Prints xi, F and the dissipation; ctest compares with the C++ engine
! (tests/capi/vector_orbit.cpp). SI units.
program orbit
  use, intrinsic :: iso_c_binding
  use elfric_binding
  implicit none
  real(c_double), parameter :: f = 0.3d0, zeta = 2d-6, r = 0.2d-6, pi = 4 * atan(1d0)
  integer, parameter :: per_turn = 32
  type(c_ptr) :: pair = c_null_ptr, law = c_null_ptr, engine = c_null_ptr
  type(elfric_pair_constants) :: constants
  type(elfric_vector_contact) :: c
  real(c_double), allocatable :: state(:), states(:, :)
  real(c_double) :: t, lab(9), tilted(9), zetas(2), xi_x(2), xi_y(2), fx(2), fy(2)
  integer(c_size_t) :: bytes, done
  integer :: k

  call check(elfric_pair_equal(210d9, 0.3d0, pair), "pair")
  call check(elfric_pair_get(pair, constants), "pair constants")
  call check(elfric_law_create("hertz"//c_null_char, "R=0.005"//c_null_char, pair, law), "law")
  call check(elfric_engine_create(law, f, constants%compliance_ratio, c_null_ptr, engine), "engine")
  bytes = elfric_vector_state_size(engine, 16_c_int)
  allocate (state(bytes / 8))
  call check(elfric_vector_state_init(engine, 16_c_int, state, bytes), "state")

  call check(elfric_vector_step(engine, state, zeta, 0d0, 0d0, c_null_ptr), "normal loading")
  write (*, '(a)') "# xi_x xi_y Fx Fy dissipation"
  do k = 1, 2 * per_turn
    t = 2 * pi * k / per_turn
    call check(elfric_vector_step(engine, state, zeta, r * (cos(t) - 1), r * sin(t), c_null_ptr), "orbit step")
    call print_contact()
  end do

  ! The pair spins by 0.3 rad; then the normal tilts by 0.1 rad about t1 and the host's tangent basis
  ! turns by 0.5 rad about the new normal (frames as rows t1, t2, n).
  call check(elfric_vector_twist(engine, state, 0.3d0), "twist")
  call print_contact()
  lab = [1d0, 0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 0d0, 1d0]
  tilted = [cos(0.5d0), sin(0.5d0) * cos(0.1d0), sin(0.5d0) * sin(0.1d0), &
            -sin(0.5d0), cos(0.5d0) * cos(0.1d0), cos(0.5d0) * sin(0.1d0), 0d0, -sin(0.1d0), cos(0.1d0)]
  call check(elfric_vector_tilt(engine, state, lab, tilted), "tilt")
  call print_contact()

  ! A batch of two contacts, one block a column.
  allocate (states(bytes / 8, 2))
  call check(elfric_vector_state_init(engine, 16_c_int, states(:, 1), bytes), "state 1")
  call check(elfric_vector_state_init(engine, 16_c_int, states(:, 2), bytes), "state 2")
  zetas = [zeta, zeta]
  xi_x = [r, 0d0]
  xi_y = [0d0, r]
  call check(elfric_vector_step_batch(engine, 2_c_size_t, states, bytes, zetas, 0_c_size_t, xi_x, 0_c_size_t, &
                                      xi_y, 0_c_size_t, fx, 0_c_size_t, fy, 0_c_size_t, done), "batch")
  write (*, '(a, 4es25.16e3)') "batch ", fx(1), fy(1), fx(2), fy(2)

  deallocate (state, states)
  call elfric_engine_destroy(engine)
  call elfric_law_destroy(law)
  call elfric_pair_destroy(pair)

contains

  subroutine print_contact()
    call check(elfric_vector_contact_get(engine, state, c), "query")
    write (*, '(5es25.16e3)') c%xi_x, c%xi_y, c%tangential_force_x, c%tangential_force_y, c%dissipation
  end subroutine

end program
