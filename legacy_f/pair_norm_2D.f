c     pair_norm_2D -- colour-gradient sums of one fluid pair (thesis
c     Eq. 18, spec microsph.md 2 item 2): with dc = c_j - c_i,
c     n_i += V_j dc grad_i W and n_j += V_i dc grad_i W, with the
c     uncorrected gradient of the run's kernel.
      subroutine pair_norm_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab, dc

      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      dc = colour(j) - colour(i)
      anx(i) = anx(i) + pVol(j)*dc*frx
      anz(i) = anz(i) + pVol(j)*dc*frz
      anx(j) = anx(j) + pVol(i)*dc*frx
      anz(j) = anz(j) + pVol(i)*dc*frz
      end
