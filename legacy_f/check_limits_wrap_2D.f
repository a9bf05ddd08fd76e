c     check_limits_wrap_2D -- moves particle i that crossed the
c     x-periodic container limit back in from the other side; the sum
c     is formed in double and rounded to single (also for double XZ).
c     Spec algorithm.md 12, 17.15.
      subroutine check_limits_wrap_2D(i)
      include 'common.2D'
      integer i
      real sx

      if (xp(i) .gt. xmax_container) then
         sx = (xp(i) - xmax_container_double) + xmin_container_double
      else
         sx = xmax_container_double - (xmin_container_double - xp(i))
      endif
      xp(i) = sx
      end
