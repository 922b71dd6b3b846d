! SPDX-License-Identifier: MIT
! A Fortran 2008 program using the generated module rcpack for 3-D packing
! (section 7 of rcpack.h): the struct sizes, rcp_spheres, one packing, k
! packings, a refused option, and a progress callback (type(c_funptr)) with
! a user pointer (type(c_ptr)) that stops the call.
module pack3d_callback
  use, intrinsic :: iso_c_binding
  use rcpack
  implicit none
  integer(c_int64_t) :: seen_struct_size = -1
contains
  ! Counts its calls in the integer user points to, keeps the library's
  ! sizeof(rcp_pack3d_progress), and asks the call to stop.
  function stop_now(user, p) bind(C) result(res)
    type(c_ptr), value :: user
    type(rcp_pack3d_progress), intent(in) :: p
    integer(c_int) :: res
    integer(c_int), pointer :: calls
    call c_f_pointer(user, calls)
    calls = calls + 1
    seen_struct_size = p%struct_size
    res = 1
  end function stop_now
end module pack3d_callback

program test_pack3d
  use, intrinsic :: iso_c_binding
  use rcpack
  use pack3d_callback
  implicit none
  integer, parameter :: n = 300
  real(c_double), parameter :: pi = 3.14159265358979323846_c_double
  type(c_ptr) :: d
  type(rcp_pack3d_options) :: o
  type(rcp_pack3d_result) :: r, r2, many(2)
  type(rcp_pack3d_progress) :: progress_struct
  real(c_double), allocatable :: diameters(:), positions(:), radii(:), positions2(:), radii2(:)
  integer(c_int64_t) :: counts(1), warnings, n_min
  integer(c_int), target :: calls
  procedure(rcp_pack3d_options_progress), pointer :: callback
  real(c_double) :: volume
  integer :: failures

  failures = 0
  allocate(diameters(n), positions(3 * n), radii(n), positions2(6 * n), radii2(2 * n))

  ! The bind(C) types have the C structs' sizes (the progress struct's is
  ! checked against the library's sizeof below).
  call check(c_sizeof(o) == RCPACK_PACK3D_OPTIONS_SIZE_V1, 'c_sizeof(rcp_pack3d_options) == header size')
  call check(c_sizeof(r) == RCPACK_PACK3D_RESULT_SIZE_V1, 'c_sizeof(rcp_pack3d_result) == header size')

  call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create')
  call check(rcp_dist_add_mono(d, 1.0_c_double, 1.0_c_double) == RCP_SUCCESS, 'add_mono')

  ! rcp_spheres: n monodisperse spheres of diameter 1, all in component 1.
  counts = -1
  call check(rcp_spheres(d, n, diameters, counts, warnings, n_min) == RCP_SUCCESS, 'rcp_spheres')
  call check(counts(1) == n .and. all(diameters == 1.0_c_double), 'rcp_spheres: n spheres of diameter 1')
  call check(warnings == 0 .and. n_min >= 2 .and. n_min <= n, 'rcp_spheres: no warning, n_min <= n')
  call check(rcp_spheres(d, 1, diameters) == RCP_EN_RANGE, 'rcp_spheres(n = 1): EN_RANGE')

  ! The defaults, then one packing of n spheres.
  o%struct_size = c_sizeof(o)
  call check(rcp_pack3d_defaults(o) == RCP_SUCCESS, 'rcp_pack3d_defaults')
  call check(o%spheres == RCPACK_PACK3D_SPHERES_DEFAULT .and. o%seed == 1_c_int64_t, 'defaults: spheres, seed')
  call check(o%phi_init > 0.0_c_double .and. o%phi_init <= RCPACK_PACK3D_PHI_INIT_MAX, 'defaults: phi_init')
  call check(.not. c_associated(o%progress) .and. .not. c_associated(o%user), 'defaults: no callback')
  o%spheres = n
  o%seed = 5_c_int64_t
  r%struct_size = c_sizeof(r)
  call check(rcp_pack3d(d, o, r, positions, radii) == RCP_SUCCESS, 'rcp_pack3d')
  print '(a, i0, a, f10.6, a, i0, a, f6.3)', 'N = ', n, ': phi = ', r%phi, ', collisions = ', &
      r%collisions, ', contacts = ', r%contacts
  call check(r%phi > 0.55_c_double .and. r%phi < 0.70_c_double, 'phi in (0.55, 0.70)')
  call check(r%stop == RCP_PACK3D_JAMMED .and. r%jammed == 1 .and. r%seed == 5_c_int64_t, 'jammed, seed 5')
  call check(all(positions >= 0.0_c_double) .and. all(positions < r%box), 'positions in [0, L)')
  volume = sum(4.0_c_double / 3.0_c_double * pi * radii**3)
  call check(abs(volume / r%box**3 / r%phi - 1.0_c_double) < 1e-12_c_double, 'sum of sphere volumes / L^3 == phi')

  ! Without the optional arrays: the same packing.
  r2%struct_size = c_sizeof(r2)
  call check(rcp_pack3d(d, o, r2) == RCP_SUCCESS .and. r2%phi == r%phi .and. &
             r2%collisions == r%collisions, 'rcp_pack3d without arrays: the same packing')

  ! Two packings on two threads: the second is the packing of seed 5 above.
  o%seed = 4_c_int64_t
  many(:)%struct_size = c_sizeof(r)
  call check(rcp_pack3d_many(d, o, 2_c_int, 2_c_int, many, positions2, radii2) == RCP_SUCCESS, 'rcp_pack3d_many')
  call check(many(2)%seed == 5_c_int64_t .and. many(2)%phi == r%phi, 'packing 2 of seed 4 is seed 5')
  call check(all(positions2(3 * n + 1:) == positions) .and. all(radii2(n + 1:) == radii), &
             'packing 2: the positions and radii of seed 5')
  call check(many(1)%seed == 4_c_int64_t .and. many(1)%phi /= r%phi, 'packing 1: seed 4, another phi')
  o%seed = 5_c_int64_t

  ! A refused option changes nothing.
  r2%phi = -1.0_c_double
  o%phi_init = 0.7_c_double
  call check(rcp_pack3d(d, o, r2) == RCP_EINVAL .and. r2%phi == -1.0_c_double, 'phi_init 0.7: EINVAL, r unchanged')
  call check(rcp_pack3d_defaults(o) == RCP_SUCCESS, 'rcp_pack3d_defaults again')
  o%spheres = n

  ! A callback through the abstract interface: called, and it cancels.
  callback => stop_now
  calls = 0
  o%progress = c_funloc(callback)
  o%user = c_loc(calls)
  call check(rcp_pack3d(d, o, r2) == RCP_ECANCELLED, 'callback returning 1: ECANCELLED')
  call check(calls == 1, 'the callback ran once')
  call check(seen_struct_size == c_sizeof(progress_struct), 'c_sizeof(rcp_pack3d_progress) == the library''s sizeof')

  call rcp_dist_destroy(d)
  if (failures > 0) then
    print '(i0, a)', failures, ' check(s) failed'
    error stop 1
  end if
  print '(a)', 'test_pack3d: all checks passed'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', 'FAILED: ', what
      failures = failures + 1
    end if
  end subroutine check

end program test_pack3d
