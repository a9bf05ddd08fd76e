c     div_function -- the curvature of the interface particles (thesis
c     Eq. 19 with the renormalisation over the interface neighbours of
c     spec microsph.md 2 item 3): k = -num/(V W(0) + den); k = 0 off the
c     interface.
      subroutine div_function
      include 'common.2D'
      integer i

      do i = 1, np
         curv_num(i) = 0.
         curv_den(i) = 0.
         curv(i) = 0.
      enddo
      call cell_pairs_2D(7)
      do i = nb + 1, np
         if (i_interface(i) .eq. 1) then
            curv_den(i) = curv_den(i) + pVol(i)*adh
            curv(i) = -curv_num(i)/curv_den(i)
         endif
      enddo
      end
