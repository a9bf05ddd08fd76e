! tok_native.f90 -- for tests/test_c_deck_reader.sh: each input line is
! one value, read by gfortran's own list-directed internal READ into an
! INTEGER, a REAL and a DOUBLE PRECISION target from a 256-character
! buffer, as legacy_f/gen/deck_conv.f does; prints the value (bits for
! reals) or x when the READ fails.
program tok_native
implicit none
character(len=256) :: val
integer :: ios, iv
real :: r
double precision :: d
do
  read(5, '(A)', iostat=ios) val
  if (ios /= 0) exit
  read(val, *, iostat=ios) iv
  if (ios == 0) then
    write(6, '(A,I0)', advance='no') 'I ', iv
  else
    write(6, '(A)', advance='no') 'I x'
  end if
  read(val, *, iostat=ios) r
  if (ios == 0) then
    write(6, '(A,Z8.8)', advance='no') ' R ', r
  else
    write(6, '(A)', advance='no') ' R x'
  end if
  read(val, *, iostat=ios) d
  if (ios == 0) then
    write(6, '(A,Z16.16)') ' D ', d
  else
    write(6, '(A)') ' D x'
  end if
end do
end program
