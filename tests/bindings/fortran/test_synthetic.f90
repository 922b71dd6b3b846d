! SPDX-License-Identifier: MIT
! Calls every function of synthetic.h through the module generated from it.
program test_synthetic
  use, intrinsic :: iso_c_binding
  use synthetic
  implicit none
  type(c_ptr) :: o
  real(c_double) :: vals(4)
  integer(c_int64_t) :: count, outv(3)
  integer(c_int) :: flag, ivals(3), length
  integer(c_int8_t), target :: buf(2)
  integer :: failures
  type(syn_record) :: rec
  real(c_double) :: total
  type(syn_options) :: opt
  character(kind=c_char, len=6), target :: label
  real(c_double), target :: tgt
  type(syn_arrays) :: arr

  failures = 0
  call check(SYN_INT == 7 .and. SYN_NEG == -5 .and. SYN_DERIVED == 15, 'int constants')
  call check(SYN_BIG == 3_c_int64_t * 2_c_int64_t**33 .and. kind(SYN_BIG) == c_int64_t, 'int64 constant')
  call check(abs(SYN_DBL - 2.5e-3_c_double) < 1e-18_c_double .and. kind(SYN_DBL) == c_double, 'double constant')
  call check(SYN_A == -1 .and. SYN_B == 0 .and. SYN_C == 10, 'enum')

  call check(syn_create(o) == 0 .and. c_associated(o), 'handle ** out')
  call check(syn_set(o, 1.5_c_double) == 0, 'handle by value, double by value')
  vals = 0
  count = -1
  flag = -1
  call check(syn_fill(o, 4_c_int64_t, vals, count, flag) == 0, 'syn_fill')
  call check(all(abs(vals - [1.5_c_double, 3.0_c_double, 4.5_c_double, 6.0_c_double]) < 1e-15_c_double), &
             'output array ("vals must hold")')
  call check(count == 4_c_int64_t .and. flag == 1, 'single output values')
  call check(abs(syn_sum(3_c_int64_t, [1.0_c_double, 2.0_c_double, 4.0_c_double]) - 7.0_c_double) &
             < 1e-15_c_double, 'double result, const array')
  call check(syn_twice(2_c_int64_t**40) == 2_c_int64_t**41, 'int64 result and argument')
  call check(syn_twice(21) == 42_c_int64_t, 'default-integer argument through the generic')
  call check(abs(syn_sum(3, [1.0_c_double, 2.0_c_double, 4.0_c_double]) - 7.0_c_double) < 1e-15_c_double, &
             'default-integer n with an array')
  call check(syn_ints(3_c_int64_t, [1_c_int64_t, 2_c_int64_t, 2_c_int64_t**35], outv, ivals, 3.9_c_double, &
             2_c_int) == 0, 'syn_ints')
  call check(all(outv == [5_c_int64_t, 7_c_int64_t, 2_c_int64_t**36 + 3_c_int64_t]), 'int64 arrays')
  call check(all(ivals == [0, 1, 2]), 'int array')
  call check(syn_name_f(0_c_int) == 'alpha' .and. syn_name_f(1_c_int) == 'beta', 'string helper')
  call check(syn_label('hello' // c_null_char, length) == 0 .and. length == 5, 'const char * argument')
  buf = 0
  call check(syn_void_ptr(c_loc(buf), 9_c_int64_t) == 0 .and. buf(1) == 9, 'void * argument')
  call syn_destroy(o)

  call check(syn_rec_fill(rec, 6) == int(c_sizeof(rec), c_int), 'struct size as in C')
  call check(rec%id == 6_c_int64_t .and. rec%flag == -6 .and. rec%value == 3.0_c_double, 'struct fields')
  call check(rec%name(1) == 'r' .and. rec%name(3) == 'c' .and. rec%name(4) == c_null_char, 'struct char field')
  call check(syn_rec_total(rec, total) == 0 .and. total == 3.0_c_double, 'const struct pointer')
  total = 0.0_c_double
  call check(syn_maybe([1.0_c_double, 2.0_c_double], total) == 3.0_c_double .and. total == 3.0_c_double, &
             'optional arguments given')
  call check(syn_maybe() == -1.0_c_double, 'optional arguments left out: NULL')
  label = 'abcd' // c_null_char
  tgt = 0.0_c_double
  opt = syn_options(0_c_int64_t, 10_c_int, 0_c_int, c_loc(label), c_loc(tgt))
  call check(syn_opt_len(opt, length) == int(c_sizeof(opt), c_int) .and. c_sizeof(opt) == 32_c_size_t, &
             'struct with pointer fields: size as in C')
  call check(length == 14 .and. tgt == 2.5_c_double, 'pointer fields reach C')
  opt%label = c_null_ptr
  opt%target = c_null_ptr
  call check(syn_opt_len(opt, length) == 32 .and. length == 9, 'NULL pointer fields')
  arr%ivals = [4, 5, 6]
  call check(syn_arrays_fill(arr) == int(c_sizeof(arr), c_int) .and. c_sizeof(arr) == 64_c_size_t, &
             'struct with array fields: size as in C')
  call check(size(arr%ivals) == SYN_N_VALUES .and. size(arr%big) == 2 .and. size(arr%dvals) == 3, &
             'array fields have their C sizes')
  call check(arr%tail == 15, 'an int array field reaches C')
  call check(arr%n == 3 .and. all(arr%ivals == [1, 11, 21]), 'int array field from C')
  call check(all(arr%big == [2_c_int64_t**33, 2_c_int64_t**33 + 1]), 'int64_t array field from C')
  call check(all(arr%dvals == [0.5_c_double, 1.5_c_double, 2.5_c_double]), 'double array field from C')
  if (failures /= 0) then
    print '(i0, a)', failures, ' check(s) failed'
    error stop 1
  end if
  print '(a)', 'synthetic: all checks passed'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      print '(a)', 'FAIL: ' // what
      failures = failures + 1
    end if
  end subroutine check

end program test_synthetic
