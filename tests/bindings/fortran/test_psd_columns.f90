! SPDX-License-Identifier: MIT
! A Fortran 2008 program using the generated module rcpack: a file with two
! samples (tests/data/psd/two_samples.csv, columns 3 and 4) read through
! rcp_psd_options, by number and by header (column_name, a type(c_ptr) set
! with c_loc), and listed by rcp_psd_file_columns. The data directory comes
! from the environment (RCPACK_DATA, tests/data).
program test_psd_columns
  use, intrinsic :: iso_c_binding
  use rcpack
  implicit none
  integer :: failures, length, status
  character(len=:), allocatable :: data, two
  character(kind=c_char, len=32), target :: name
  type(rcp_psd_options) :: opt
  type(rcp_psd_info) :: info
  integer(c_int) :: columns(8), count, s
  real(c_double) :: phi_a, phi_b, phi

  failures = 0
  call get_environment_variable('RCPACK_DATA', length=length, status=status)
  if (status /= 0) then
    print '(a)', 'RCPACK_DATA (tests/data) is not set'
    error stop 2
  end if
  allocate(character(len=length) :: data)
  call get_environment_variable('RCPACK_DATA', data)
  allocate(character(len=length + 21) :: two)  ! (not by assignment: gfortran's maybe-uninitialized)
  two = data // '/psd/two_samples.csv' // c_null_char

  call check(c_sizeof(info) == int(RCPACK_PSD_INFO_SIZE_V3, c_size_t), 'rcp_psd_info: RCPACK_PSD_INFO_SIZE_V3 bytes')
  call check(c_sizeof(opt) == int(RCPACK_PSD_OPTIONS_SIZE_V1, c_size_t), &
             'rcp_psd_options: RCPACK_PSD_OPTIONS_SIZE_V1 bytes')
  info%struct_size = c_sizeof(info)
  opt = rcp_psd_options(c_sizeof(opt), RCP_PSD_AUTO, RCP_UNIT_NONE, 0, 0, c_null_ptr)

  ! The candidate value columns: 3 and 4, and a size query (capacity 0).
  columns = -1
  count = -1
  s = rcp_psd_file_columns(two, opt, columns, size(columns), count, info)
  call check(s == RCP_SUCCESS, 'rcp_psd_file_columns')
  call check(count == 2 .and. all(columns(1:2) == [3, 4]) .and. columns(3) == -1, &
             'rcp_psd_file_columns lists columns 3 and 4')
  count = -1
  s = rcp_psd_file_columns(two, opt, columns, 0, count, info)
  call check(s == RCP_SUCCESS .and. count == 2, 'rcp_psd_file_columns with capacity 0 counts them')

  ! The one-sample twins.
  phi_a = file_phi('/psd/plain_powder.csv', opt)
  phi_b = file_phi('/psd/plain_powder_q.csv', opt)
  call check(abs(phi_a - phi_b) > 1e-6_c_double, 'the twins are different samples')

  ! Several candidates and no column chosen: refused, the candidates counted.
  ! (The status is kept first: Fortran may evaluate the operands of .and.
  ! in any order, and read_phi sets info and phi.)
  s = read_phi(opt, phi)
  call check(s == RCP_EAMBIGUOUS .and. info%value_columns == 2, &
             'no column chosen: RCP_EAMBIGUOUS, value_columns = 2')
  ! Version 3: the option that would decide (a column, no values), and the
  ! message in C's spelling after the reader's words (message_base bytes).
  call check(info%decide_by == RCP_PSD_DECIDE_COLUMN .and. info%n_decide_values == 0, &
             'no column chosen: decide_by = RCP_PSD_DECIDE_COLUMN')
  call check(info%message_base > 0 .and. info%message_base + 6 < RCPACK_PSD_MESSAGE_SIZE, &
             'message_base inside the message')
  if (info%message_base > 0 .and. info%message_base + 6 < RCPACK_PSD_MESSAGE_SIZE) &
    call check(all(info%message(info%message_base + 1:info%message_base + 6) == &
                   [' ', 'w', 'i', 't', 'h', ' ']), 'the message goes on with " with " at message_base')

  ! column = 4: plain_powder_q.csv's phi.
  opt%column = 4
  s = read_phi(opt, phi)
  call check(s == RCP_SUCCESS, 'column = 4')
  call check(abs(phi - phi_b) <= 1e-12_c_double, 'column = 4 gives plain_powder_q.csv''s phi')
  call check(info%value_column == 4 .and. info%value_columns == 2, 'info%value_column = 4 of 2')
  call check(starts_with(info%value_name, 'Sample B (%)'), 'info%value_name = "Sample B (%)"')
  opt%column = 3
  s = read_phi(opt, phi)
  call check(s == RCP_SUCCESS .and. abs(phi - phi_a) <= 1e-12_c_double, 'column = 3 gives plain_powder.csv''s phi')

  ! By its header: column_name points at a NUL-terminated Fortran string.
  opt%column = 0
  name = 'Sample A (%)' // c_null_char
  opt%column_name = c_loc(name)
  s = read_phi(opt, phi)
  call check(s == RCP_SUCCESS .and. abs(phi - phi_a) <= 1e-12_c_double .and. info%value_column == 3, &
             'column_name = "Sample A (%)" gives plain_powder.csv''s phi')
  opt%column = 3
  s = read_phi(opt, phi)
  call check(s == RCP_EINVAL, 'column and column_name both given: RCP_EINVAL')

  if (failures /= 0) then
    print '(i0, a)', failures, ' check(s) failed'
    error stop 1
  end if
  print '(a, f15.12, a, f15.12)', 'phi(column 3) = ', phi_a, ', phi(column 4) = ', phi_b
  print '(a)', 'all Fortran psd checks passed'

contains

  ! rcp_dist_add_psd_file_opt of two_samples.csv into a new distribution;
  ! phi with 16000 rods on success.
  integer(c_int) function read_phi(o, p) result(s)
    type(rcp_psd_options), intent(in) :: o
    real(c_double), intent(out) :: p
    type(c_ptr) :: d
    p = -1.0_c_double
    call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create')
    s = rcp_dist_add_psd_file_opt(d, two, o, 1.0_c_double, info)
    if (s == RCP_SUCCESS) call check(rcp_phi(d, 16000, p) == RCP_SUCCESS, 'rcp_phi')
    call rcp_dist_destroy(d)
  end function read_phi

  ! phi with 16000 rods of a one-sample file of the data directory.
  real(c_double) function file_phi(file, o) result(p)
    character(len=*), intent(in) :: file
    type(rcp_psd_options), intent(in) :: o
    type(c_ptr) :: d
    p = -1.0_c_double
    call check(rcp_dist_create(d) == RCP_SUCCESS, 'rcp_dist_create')
    call check(rcp_dist_add_psd_file_opt(d, data // file // c_null_char, o, 1.0_c_double, info) == RCP_SUCCESS, &
               'read ' // file)
    call check(rcp_phi(d, 16000, p) == RCP_SUCCESS, 'rcp_phi of ' // file)
    call rcp_dist_destroy(d)
  end function file_phi

  logical function starts_with(chars, str)
    character(kind=c_char), intent(in) :: chars(:)
    character(len=*), intent(in) :: str
    integer :: i
    starts_with = size(chars) > len(str)
    do i = 1, min(len(str), size(chars))
      starts_with = starts_with .and. chars(i) == str(i:i)
    end do
    if (starts_with) starts_with = chars(len(str) + 1) == c_null_char
  end function starts_with

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(a)', 'FAIL: ' // what
      failures = failures + 1
    end if
  end subroutine check

end program test_psd_columns
