! fortran_read_ref.f90 -- gfortran's own formatted input for the C reader
! test (tests/test_c_units.sh): for tricky hand-written fields and for the
! E16.8 text of pseudo-random REAL(4) and REAL(8) values, one line per
! field: the 16-character field, then the bits read with (E16.8) into
! REAL(4) and REAL(8) in hex (or ERR), between '|' separators.
program fortran_read_ref
  implicit none
  character(len=16) :: fields(40), f
  integer :: i, n, ios
  integer(8) :: s, b8
  integer(4) :: b4
  real(4) :: x4
  real(8) :: x8
  character(len=8) :: h4
  character(len=16) :: h8
  fields = [character(len=16) :: '  0.45000000E-01', ' -0.15000000E-01', &
    '  0.00000000E+00', ' -0.00000000E+00', '  0.10000000+101', &
    '  0.29999999E-01', '        12345678', '       -12345678', &
    '             1.5', '          1.0D-3', '         2.5d+02', &
    '          7.25e0', '       .5E1     ', '  3 . 1 4 E 0 0 ', &
    '          1.0Q00', '        -0.5-003', '   1.00000005E00', &
    '  0.99999997E-04', '   9.99999975E-5', '     1.17549435E-38', &
    '  1.40129846E-45', '  0.34028235E+39', '             abc', &
    '        1.0E+0x ', '      --1.0     ', '          1.0E  ', &
    '           1..5 ', '               +', '               .', &
    '             1e3', '        0.1E-300', '  0.12345678E+02', &
    '  0.88888888E+08', '  0.19999999E+01', '     0.3333333333', &
    '   100000000000.', '            -0.0', '            1.E5', &
    '     +1.25D+01  ', '  0.00000001E+00']
  do i = 1, size(fields)
    call one(fields(i))
  end do
  s = 777_8
  do i = 1, 4000
    s = mod(s * 6364136223846793005_8 + 1442695040888963407_8, huge(s))
    b4 = int(ishft(s, -20), 4)
    x4 = transfer(b4, x4)
    if (x4 /= x4 .or. abs(x4) > huge(x4)) cycle
    write(f, '(e16.8)') x4
    call one(f)
    b8 = ior(ishft(int(mod(ishft(s, -8), 600_8) + 723, 8), 52), iand(s, 4503599627370495_8))
    x8 = transfer(b8, x8)
    write(f, '(e16.8)') x8
    call one(f)
  end do
contains
  subroutine one(fld)
    character(len=16) :: fld
    read(fld, '(e16.8)', iostat=ios) x4
    if (ios == 0) then
      write(h4, '(z8.8)') transfer(x4, b4)
    else
      h4 = 'ERR'
    end if
    read(fld, '(e16.8)', iostat=ios) x8
    if (ios == 0) then
      write(h8, '(z16.16)') transfer(x8, b8)
    else
      h8 = 'ERR'
    end if
    write(*, '(a,a,a,a,a,a)') fld, '|', trim(h4), '|', trim(h8), '|'
  end subroutine
end program
