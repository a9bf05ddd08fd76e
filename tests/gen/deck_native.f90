! Reference for test_deck_reader.sh: five list-directed READs from
! standard input done by gfortran itself (targets preset to sentinels, so
! that a null value shows), printing each result, or ERR k when read k
! fails, leaves a target undefined or reads a non-finite real.
program native
implicit none
integer :: i1,i2,i3,i4,i5, ios, k
real :: r1,r2,r3,r4
double precision :: d1,d2
integer, parameter :: IS=-123456789
real, parameter :: RS=-1.2345e-30
double precision, parameter :: DS=-1.2345d-300
k=1
i1=IS
read(5,*,iostat=ios) i1
if (ios/=0 .or. i1==IS) goto 9
print '(A,I0)', 'R1 ', i1
k=2; r1=RS; i2=IS
read(5,*,iostat=ios) r1, i2
if (ios/=0 .or. r1==RS .or. i2==IS .or. .not.fin(r1)) goto 9
print '(A,Z8.8,1X,I0)', 'R2 ', r1, i2
k=3; d1=DS; d2=DS
read(5,*,iostat=ios) d1, d2
if (ios/=0 .or. d1==DS .or. d2==DS .or. .not.find(d1) .or. .not.find(d2)) goto 9
print '(A,Z16.16,1X,Z16.16)', 'R3 ', d1, d2
k=4; r2=RS; r3=RS; r4=RS
read(5,*,iostat=ios) r2, r3, r4
if (ios/=0 .or. r2==RS .or. r3==RS .or. r4==RS .or. .not.(fin(r2).and.fin(r3).and.fin(r4))) goto 9
print '(A,3(Z8.8,1X))', 'R4 ', r2, r3, r4
k=5; i3=IS; i4=IS; i5=IS
read(5,*,iostat=ios) i3, i4, i5
if (ios/=0 .or. i3==IS .or. i4==IS .or. i5==IS) goto 9
print '(A,3(I0,1X))', 'R5 ', i3, i4, i5
stop
9 print '(A,I0)', 'ERR ', k
contains
logical function fin(x)
real :: x
fin = x==x .and. abs(x)<=huge(x)
end function
logical function find(x)
double precision :: x
find = x==x .and. abs(x)<=huge(x)
end function
end program
