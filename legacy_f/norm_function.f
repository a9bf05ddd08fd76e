c     norm_function -- the colour gradient n of every fluid particle
c     (thesis Eq. 18, spec microsph.md 2 item 2), its length, the
c     interface flag |n| > eps_n/h and the unit normal (0 off the
c     interface).  Boundary particles have n = 0.
      subroutine norm_function
      include 'common.2D'
      integer i
      real thr

      do i = 1, np
         anx(i) = 0.
         anz(i) = 0.
         anorm(i) = 0.
         unx(i) = 0.
         unz(i) = 0.
         i_interface(i) = 0
      enddo
      call cell_pairs_2D(6)
      thr = eps_n/h
      do i = nb + 1, np
         anorm(i) = sqrt(anx(i)*anx(i) + anz(i)*anz(i))
         if (anorm(i) .gt. thr) then
            i_interface(i) = 1
            unx(i) = anx(i)/anorm(i)
            unz(i) = anz(i)/anorm(i)
         endif
      enddo
      end
