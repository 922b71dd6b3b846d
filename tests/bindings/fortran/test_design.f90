! SPDX-License-Identifier: MIT
! CTest fortran_program_design: the optimizer and the viscosity law through the
! generated Fortran module: sigma, lower and upper given in full, then left
! out (optional arguments: NULL in C), with default-integer k and n.
program fortran_design
  use, intrinsic :: iso_c_binding
  use rcpack
  implicit none
  real(c_double) :: d43(3) = [1.0_c_double, 3.0_c_double, 10.0_c_double]
  real(c_double) :: sigma(3) = 0.0_c_double, lower(3) = 0.0_c_double, upper(3) = 1.0_c_double
  real(c_double) :: x(3), phi, size, eta, phi_check, x_opt(3), phi_opt
  integer(c_int64_t) :: evals
  integer(c_int) :: s
  type(c_ptr) :: d
  integer :: i, fails = 0

  s = rcp_optimize_shares(3_c_int, d43, sigma, lower, upper, 2000_c_int64_t, x, phi, evals, size)
  if (s == RCP_EUNSUPPORTED) then
    print '(a)', 'skipped: librcpack built without GSL'
    stop
  end if
  call check(s == RCP_SUCCESS, 'rcp_optimize_shares succeeds')
  call check(abs(sum(x) - 1.0_c_double) < 1e-14_c_double, 'shares sum to 1')
  call check(evals > 10_c_int64_t, 'evaluations reported')
  ! phi_out is rcp_phi of the mixture at the shares returned.
  s = rcp_dist_create(d)
  do i = 1, 3
    s = ior(s, rcp_dist_add_mono(d, d43(i), x(i)))
  end do
  s = ior(s, rcp_phi(d, 2000_c_int64_t, phi_check))
  call rcp_dist_destroy(d)
  call check(s == RCP_SUCCESS .and. phi_check == phi, 'phi_out equals rcp_phi at the shares')
  call check(phi > 0.84_c_double .and. phi < 0.842_c_double, 'tridisperse 1 : 3 : 10 optimum near 0.841')
  ! The same call with sigma, lower, upper, evaluations and simplex_size left
  ! out and default integers: the same shares and phi, bit for bit.
  x_opt = -1.0_c_double
  phi_opt = -1.0_c_double
  s = rcp_optimize_shares(3, d43, n=2000, shares_out=x_opt, phi_out=phi_opt)
  call check(s == RCP_SUCCESS .and. all(x_opt == x) .and. phi_opt == phi, 'optional arguments left out: same result')
  ! An upper bound binds exactly.
  upper(3) = 0.5_c_double
  s = rcp_optimize_shares(3_c_int, d43, sigma, lower, upper, 2000_c_int64_t, x, phi, evals, size)
  call check(s == RCP_SUCCESS .and. x(3) == 0.5_c_double, 'upper bound 0.5 on the largest size binds')
  s = rcp_optimize_shares(0_c_int, d43, sigma, lower, upper, 2000_c_int64_t, x, phi, evals, size)
  call check(s == RCP_EINVAL, 'k = 0 is RCP_EINVAL')

  s = rcp_kd_viscosity(0.32_c_double, 0.64_c_double, 2.5_c_double, eta)
  call check(s == RCP_SUCCESS .and. abs(eta - 2.0_c_double**1.6_c_double) < 1e-13_c_double, 'Krieger-Dougherty')
  s = rcp_kd_viscosity(0.64_c_double, 0.64_c_double, 2.5_c_double, eta)
  call check(s == RCP_ERANGE, 'phi = phi_max is RCP_ERANGE')

  if (fails > 0) error stop 'fortran_design failed'
  print '(a, f10.6, a, 3f8.4)', 'fortran_design: ok; with x3 <= 0.5: phi_max = ', phi, ' at shares ', x
contains
  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(*), intent(in) :: what
    if (.not. ok) then
      print '(2a)', 'FAILED: ', what
      fails = fails + 1
    end if
  end subroutine check
end program fortran_design
