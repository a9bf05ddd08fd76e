c     densityFilter_Shepard_2D -- zeroth-order (Shepard) density
c     filter of the fluid particles, on the cell lists of the last
c     force evaluation and the current positions.
c     Spec algorithm.md 8, 17.14 (Shepard).
      subroutine densityFilter_Shepard_2D
      include 'common.2D'
      integer i

      do i = nstart, np
         sum_wab(i)  = 0.
         rhop_sum(i) = 0.
      enddo
      call cell_pairs_2D(2)
      do i = nb + 1, np
         sum_wab(i)  = sum_wab(i) + adh*pm(i)/rhop(i)
         rhop_sum(i) = rhop_sum(i) + adh*pm(i)
         rhop(i) = rhop_sum(i)/sum_wab(i)
         pVol(i) = pm(i)/rhop(i)
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo
      end
