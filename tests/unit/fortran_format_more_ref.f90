! fortran_format_more_ref.f90 -- gfortran's own output for
! tests/test_c_fortran_format_more.sh (the layouts added to
! compat/io/fortran_format for the C generator): G15.7 of REAL(4) values
! (pseudo-random bit patterns, every REAL(4) within 300 ulps of the
! powers of ten 10^-2 .. 10^8, edge values) and I6 / I12 of integers.
program fortran_format_more_ref
  implicit none
  integer :: i, j, k
  integer(8) :: s
  integer(4) :: b4, iv
  real(4) :: f, c
  real(4) :: edge(16)
  integer(4) :: iedge(12)
  edge = [0.0, -0.0, 0.1, 0.099999994, 1.0e7, 9999999.0, 9999999.5, 9999998.0, &
          1.0, -3.5, 1.0e-5, 123456.7, 0.99999994, 1.0e-40, 3.4e38, 16777.125]
  iedge = [0, 1, -1, 999999, -99999, 1000000, -100000, 2147483647, -2147483647, &
           123456789, 99999999, -12345678]
  do i = 1, 16
    call outg(edge(i))
  end do
  do k = -2, 8
    c = 10.0**k
    if (k == -1) c = 0.1
    b4 = transfer(c, b4)
    do j = -300, 300
      f = transfer(b4 + j, f)
      call outg(f)
      call outg(-f)
    end do
  end do
  s = 4242_8
  do i = 1, 20000
    s = mod(s * 6364136223846793005_8 + 1442695040888963407_8, huge(s))
    b4 = int(ishft(s, -20), 4)
    if (mod(i, 3) == 0) b4 = iand(b4, int(z'80FFFFFF', 4)) + int(z'3E000000', 4)
    if (mod(i, 3) == 1) b4 = iand(b4, int(z'80FFFFFF', 4)) + int(z'4A000000', 4)
    f = transfer(b4, f)
    if (f /= f .or. abs(f) > huge(f)) cycle
    call outg(f)
  end do
  do i = 1, 12
    write(*, '(a,i0,a,i6,a,i12,a)') 'i ', iedge(i), '|', iedge(i), '|', iedge(i), '|'
  end do
  do i = 1, 2000
    s = mod(s * 6364136223846793005_8 + 1442695040888963407_8, huge(s))
    iv = int(ishft(s, -33), 4) - 1073741824
    iv = iv / 10**mod(i, 10)
    write(*, '(a,i0,a,i6,a,i12,a)') 'i ', iv, '|', iv, '|', iv, '|'
  end do
contains
  subroutine outg(x)
    real(4) :: x
    write(*, '(a,z8.8,a,g15.7,a)') 'f ', transfer(x, b4), '|', x, '|'
  end subroutine
end program
