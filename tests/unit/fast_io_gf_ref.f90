! fast_io_gf_ref.f90 -- gfortran's own E16.8 output and (E16.8) input for
! tests/test_fast_io_gfortran.sh, on the lines that fast_io_gf writes:
!   "f XXXXXXXX"          a REAL(4) by its bits: the value written (E16.8)
!   "d XXXXXXXXXXXXXXXX"  a REAL(8) by its bits: the value written (E16.8)
!   "r <16 columns>"      a field: read (E16.8) into REAL(4) and REAL(8),
!                         the bits in hex (or ERR), "REAL4|REAL8"
! one output line per input line.
program fast_io_gf_ref
  implicit none
  integer(8) :: hi, lo, b8
  integer(4) :: b4
  real(4) :: x4
  real(8) :: x8
  integer :: ios
  character(len=64) :: line
  character(len=16) :: h8
  character(len=8) :: h4
  do
    read(*, '(a)', iostat=ios) line
    if (ios /= 0) exit
    select case (line(1:1))
    case ('f')
      read(line(3:10), '(z8)') hi
      if (hi >= 2147483648_8) hi = hi - 4294967296_8
      b4 = int(hi, 4)
      x4 = transfer(b4, x4)
      write(*, '(e16.8)') x4
    case ('d')
      read(line(3:10), '(z8)') hi
      read(line(11:18), '(z8)') lo
      b8 = ior(ishft(hi, 32), lo)
      x8 = transfer(b8, x8)
      write(*, '(e16.8)') x8
    case ('r')
      read(line(3:18), '(e16.8)', iostat=ios) x4
      if (ios == 0) then
        write(h4, '(z8.8)') transfer(x4, b4)
      else
        h4 = 'ERR'
      end if
      read(line(3:18), '(e16.8)', iostat=ios) x8
      if (ios == 0) then
        write(h8, '(z16.16)') transfer(x8, b8)
      else
        h8 = 'ERR'
      end if
      write(*, '(a,a,a)') trim(h4), '|', trim(h8)
    end select
  end do
end program
