c     pair_Shepard_2D -- Shepard filter sums of one fluid pair:
c     sum_wab += W V, rhop_sum += m W for both particles.
c     Spec algorithm.md 8, 17.14 (Shepard).
      subroutine pair_Shepard_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab

      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      sum_wab(i)  = sum_wab(i)  + Wab*pVol(j)
      rhop_sum(i) = rhop_sum(i) + pm(j)*Wab
      sum_wab(j)  = sum_wab(j)  + Wab*pVol(i)
      rhop_sum(j) = rhop_sum(j) + pm(i)*Wab
      end
