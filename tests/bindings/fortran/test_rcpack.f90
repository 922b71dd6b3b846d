! SPDX-License-Identifier: MIT
! A Fortran 2008 program using the generated module rcpack and librcpack.so:
! real values, int64 arguments, arrays, status codes and the string helper.
program test_rcpack
  use, intrinsic :: iso_c_binding
  use rcpack
  implicit none
  type(c_ptr) :: d
  real(c_double) :: phi, phi_pack, phi_pos, line, sentinel
  real(c_double), allocatable :: rods(:), left(:), work(:)
  integer(c_int) :: major, minor, patch
  integer(c_int64_t) :: n, lwork
  integer :: failures
  type(rcp_psd_info) :: info
  character(len=:, kind=c_char), allocatable :: text

  failures = 0
  sentinel = 42.0_c_double

  call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create')
  call check(c_associated(d), 'handle is set')
  call check(rcp_dist_add_lognormal(d, 1.0_c_double, 0.5_c_double, 1.0_c_double) == RCP_SUCCESS, &
             'add_lognormal')
  phi = sentinel
  call check(rcp_phi(d, 16000_c_int64_t, phi) == RCP_SUCCESS, 'rcp_phi')
  ! Default-kind integers work through the generic interfaces: the same phi.
  phi_pack = sentinel
  call check(rcp_phi(d, 16000, phi_pack) == RCP_SUCCESS .and. phi_pack == phi, 'rcp_phi(d, 16000, phi)')
  ! docs/algorithm.md section 3: sigma = 0.5, N = 16000
  call check(abs(phi - 0.707259088814_c_double) < 1e-9_c_double, 'phi(0.5, 16000) = 0.707259088814')
  print '(a, f15.12)', 'phi(sigma=0.5, N=16000) = ', phi

  ! Rods into an assumed-size array, packed again: the same phi.
  n = 16000_c_int64_t
  allocate(rods(n), left(n))
  rods = -1.0_c_double
  call check(rcp_rods(d, n, rods) == RCP_SUCCESS, 'rcp_rods')
  call check(all(rods(1:n-1) >= rods(2:n)) .and. rods(n) > 0.0_c_double, 'rods non-increasing, positive')
  call check(rcp_pack(n, rods, RCPACK_GAP_FRACTION, phi_pack) == RCP_SUCCESS, 'rcp_pack')
  call check(abs(phi_pack - phi) < 1e-13_c_double, 'rcp_pack(rcp_rods) == rcp_phi')

  ! A caller-owned workspace (the LAPACK habit): query, allocate, call.
  call check(rcp_workspace_size(n, lwork) == RCP_SUCCESS .and. lwork == n / 2 + n / 8 + 18, &
             'rcp_workspace_size')
  allocate(work(lwork))
  phi_pack = sentinel
  call check(rcp_phi_ws(d, n, phi_pack, work, lwork) == RCP_SUCCESS .and. phi_pack == phi, &
             'rcp_phi_ws == rcp_phi')
  phi_pack = sentinel
  call check(rcp_pack_ws(n, rods, RCPACK_GAP_FRACTION, phi_pack, work, lwork) == RCP_SUCCESS &
             .and. abs(phi_pack - phi) < 1e-13_c_double, 'rcp_pack_ws == rcp_phi')
  phi_pack = sentinel
  call check(rcp_phi_ws(d, n, phi_pack, work, lwork - 1_c_int64_t) == RCP_EWORKSPACE &
             .and. phi_pack == sentinel, 'lwork too small: EWORKSPACE, phi untouched')
  deallocate(work)

  ! Positions: rods(1) at 0, no overlaps in the order of the line.
  left = sentinel
  call check(rcp_pack_positions(n, rods, RCPACK_GAP_FRACTION, left, line, phi_pos) == RCP_SUCCESS, &
             'rcp_pack_positions')
  call check(abs(phi_pos - phi) < 1e-13_c_double, 'positions phi == rcp_phi')
  call check(left(1) == 0.0_c_double .and. all(left >= 0.0_c_double) .and. all(left + rods <= line), &
             'positions inside [0, line]')
  call check(abs(sum(rods) / line - phi_pos) < 1e-12_c_double, 'phi = sum(rods) / line')

  ! Hand-worked (tests/api/test_positions.cpp): rods 2, 2, .5, .5, .5 with f = 1/2.
  call check(rcp_pack_positions(5_c_int64_t, [2.0_c_double, 2.0_c_double, 0.5_c_double, 0.5_c_double, &
             0.5_c_double], 0.5_c_double, left, line, phi_pos) == RCP_SUCCESS, 'hand-worked positions')
  call check(all(left(1:5) == [0.0_c_double, 3.75_c_double, 3.0_c_double, 6.0_c_double, 2.25_c_double]) &
             .and. line == 6.75_c_double, 'hand-worked left ends and line length')

  ! Statuses, and outputs left alone on error.
  phi = sentinel
  call check(rcp_dist_add_mono(d, -1.0_c_double, 1.0_c_double) == RCP_EINVAL, 'negative diameter: EINVAL')
  call check(rcp_dist_add_lognormal(d, 1.0_c_double, 2.0_c_double * RCPACK_SIGMA_MAX, 1.0_c_double) &
             == RCP_ERANGE, 'sigma above RCPACK_SIGMA_MAX: ERANGE')
  ! int64 really is 64 bits: 2^40 + 1 is EN_RANGE, it is not truncated to 1.
  call check(rcp_phi(d, RCPACK_MAX_RODS + 1_c_int64_t, phi) == RCP_EN_RANGE, 'n = 2^40 + 1: EN_RANGE')
  call check(rcp_phi(d, -1_c_int64_t, phi) == RCP_EN_RANGE, 'n = -1: EN_RANGE')
  call check(rcp_phi(c_null_ptr, 10_c_int64_t, phi) == RCP_ENULL, 'NULL handle: ENULL')
  call check(rcp_pack(3_c_int64_t, [1.0_c_double, 0.5_c_double, 0.6_c_double], 0.7_c_double, phi) &
             == RCP_EUNSORTED, 'unsorted rods')
  call check(phi == sentinel, 'phi untouched by failed calls')

  ! The string helper.
  call check(rcp_strerror_f(RCP_SUCCESS) == 'success', 'rcp_strerror_f(RCP_SUCCESS)')
  call check(index(rcp_strerror_f(RCP_ENULL), 'NULL') > 0, 'rcp_strerror_f(RCP_ENULL) mentions NULL')
  call check(rcp_strerror_f(RCP_EINVAL) /= rcp_strerror_f(RCP_ERANGE), 'distinct messages')
  print '(a)', 'rcp_strerror_f(RCP_EUNSORTED) = "' // rcp_strerror_f(RCP_EUNSORTED) // '"'

  call check(rcp_version(major, minor, patch) == RCP_SUCCESS, 'rcp_version')
  call check(major == RCPACK_VERSION_MAJOR .and. minor == RCPACK_VERSION_MINOR .and. &
             patch == RCPACK_VERSION_PATCH, 'version matches the module''s constants')
  major = -1
  minor = -1
  call check(rcp_version(major=major) == RCP_SUCCESS .and. major == RCPACK_VERSION_MAJOR .and. minor == -1, &
             'rcp_version with minor and patch left out')
  call check(RCPACK_GAP_FRACTION == 0.7654_c_double, 'RCPACK_GAP_FRACTION')
  call check(RCPACK_MAX_RODS == 2_c_int64_t**40, 'RCPACK_MAX_RODS')

  ! Optional arguments left out: the plan's cap alone; a sample without weights.
  call check(rcp_phi_converged_plan(d, 0, n_cap=lwork) == RCP_SUCCESS .and. lwork >= 2_c_int64_t**26, &
             'rcp_phi_converged_plan(d, 0, n_cap=...)')
  call rcp_dist_destroy(d)
  call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create (sample)')
  call check(rcp_dist_add_sample(d, 3, [1.0_c_double, 2.0_c_double, 3.0_c_double], volume=1.0_c_double) &
             == RCP_SUCCESS, 'rcp_dist_add_sample without weights')
  call check(rcp_phi(d, 3000, phi) == RCP_SUCCESS .and. phi > 0.6_c_double, 'phi of the sample')
  call rcp_dist_destroy(d)
  call rcp_dist_destroy(c_null_ptr)

  ! A size-distribution text through the bind(C) type rcp_psd_info: what
  ! was read comes back in its fields, a refusal in its message.
  call check(c_sizeof(info) == 472_c_size_t .and. RCPACK_PSD_INFO_SIZE_V3 == 472, &
             'rcp_psd_info has the C layout (472 bytes, version 3)')
  call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create (psd)')
  text = 'Size (mm);Passing (%)' // achar(10) // '0,001;0' // achar(10) // '0,002;40' // achar(10) // &
         '0,004;100' // achar(10)
  info%struct_size = c_sizeof(info)
  call check(rcp_dist_add_psd(d, text, int(len(text), c_int64_t), RCP_PSD_AUTO, RCP_UNIT_NONE, &
             1.0_c_double, info) == RCP_SUCCESS, 'rcp_dist_add_psd')
  call check(info%kind == RCP_PSD_UNDERSIZE .and. info%unit == RCP_UNIT_MM .and. info%rows == 3_c_int64_t, &
             'rcp_psd_info: undersize in mm, 3 rows')
  call check(abs(info%size_max - 4.0_c_double) < 1e-12_c_double, 'size_max in micrometres')
  call check(rcp_dist_add_psd(d, text, 10_c_int64_t, RCP_PSD_AUTO, RCP_UNIT_NONE, 1.0_c_double, info) &
             == RCP_EFORMAT .and. info%line == 1_c_int64_t .and. info%message(1) == 'l', &
             'a cut text is refused with a line and a message')
  call rcp_dist_destroy(d)

  if (failures /= 0) then
    print '(i0, a)', failures, ' check(s) failed'
    error stop 1
  end if
  print '(a)', 'all Fortran checks passed'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(a)', 'FAIL: ' // what
      failures = failures + 1
    end if
  end subroutine check

end program test_rcpack
