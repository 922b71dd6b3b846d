! SPDX-License-Identifier: MIT
! A Fortran program calling the library from an OpenMP loop: every thread its
! own distribution, default-kind integers through the generic interfaces;
! phi of each width equals the serial result bit for bit.
program test_openmp
  use, intrinsic :: iso_c_binding
  use rcpack
  implicit none
  integer, parameter :: m = 16
  real(c_double) :: serial(m), parallel(m)
  integer :: i, failures

  failures = 0
  do i = 1, m
    serial(i) = phi_of(0.1_c_double * i)
  end do
  parallel = -1.0_c_double
  !$omp parallel do schedule(dynamic)
  do i = 1, m
    parallel(i) = phi_of(0.1_c_double * i)
  end do
  !$omp end parallel do
  do i = 1, m
    if (parallel(i) /= serial(i)) then
      print '(a, i0, 2es25.17)', 'FAIL: width ', i, serial(i), parallel(i)
      failures = failures + 1
    end if
  end do
  if (failures > 0) error stop 1
  print '(a, i0, a)', 'test_openmp: ', m, ' widths, OpenMP results equal the serial ones'

contains

  function phi_of(sigma) result(phi)
    real(c_double), intent(in) :: sigma
    real(c_double) :: phi
    type(c_ptr) :: d
    phi = -2.0_c_double
    if (rcp_dist_create(d) /= RCP_SUCCESS) return
    if (rcp_dist_add_lognormal(d, 1.0_c_double, sigma, 1.0_c_double) == RCP_SUCCESS) then
      if (rcp_phi(d, 20000, phi) /= RCP_SUCCESS) phi = -3.0_c_double
    end if
    call rcp_dist_destroy(d)
  end function phi_of

end program test_openmp
