! fortran_format_ref.f90 -- gfortran's own output for the C formatter test
! (tests/test_c_fortran_format.sh): for pseudo-random REAL(4) and REAL(8)
! bit patterns across all exponents, plus edge values, one line per value:
! the bits in hex, then E16.8, ES13.7 and the list-directed field, between
! '|' separators.
program fortran_format_ref
  implicit none
  integer :: i, k
  integer(8) :: s
  integer(4) :: b4
  integer(8) :: b8
  real(4) :: f
  real(8) :: d
  character(len=64) :: ld
  real(4) :: edge4(12)
  real(8) :: edge8(10)
  edge4 = [0.0, -0.0, 0.1, 0.099999994, 1.0e9, 999999936.0, 1.0e-38, 3.4e38, &
           1.0, -2.99999992e-5, 280285.719, 123456792.0]
  edge8 = [0.0d0, -0.0d0, 0.1d0, 0.09999999999999999d0, 1.0d17, 99999999999999984.0d0, &
           1.0d-300, 1.0d300, 2.9999999999999999d-2, 1.0d100]
  s = 12345_8
  do i = 1, 12
    f = edge4(i)
    call out4(f)
  end do
  do i = 1, 20000
    s = mod(s * 6364136223846793005_8 + 1442695040888963407_8, huge(s))
    b4 = int(ishft(s, -20), 4)
    f = transfer(b4, f)
    if (f /= f .or. abs(f) > huge(f)) cycle
    call out4(f)
  end do
  do i = 1, 10
    d = edge8(i)
    call out8(d)
  end do
  do i = 1, 20000
    s = mod(s * 6364136223846793005_8 + 1442695040888963407_8, huge(s))
    k = int(mod(ishft(s, -8), 2100_8)) - 1050      ! binary exponent
    b8 = ior(ishft(int(k + 1023, 8), 52), iand(s, 4503599627370495_8))
    if (mod(i, 2) == 0) b8 = ior(b8, ishft(1_8, 63))
    d = transfer(b8, d)
    if (d /= d .or. abs(d) > huge(d)) cycle
    call out8(d)
  end do
contains
  subroutine out4(x)
    real(4) :: x
    write(ld, *) x
    write(*, '(a,z8.8,a,e16.8,a,es13.7,a,a,a)') 'f ', transfer(x, b4), '|', x, '|', x, '|', ld(1:17), '|'
  end subroutine
  subroutine out8(x)
    real(8) :: x
    write(ld, *) x
    write(*, '(a,z16.16,a,e16.8,a,es13.7,a,a,a)') 'd ', transfer(x, b8), '|', x, '|', x, '|', ld(1:26), '|'
  end subroutine
end program
