c     pair_MLS_2D -- MLS filter sums of one fluid pair.  Pass 1: the
c     moment matrix (upper triangle a11 a12 a13 a22 a23 a33 in
c     A_MLS(1..6, i)); pass 2: the corrected density sum rhop_sum.
c     Products with drx, drz and the additions are in the XZ kind.
c     Spec algorithm.md 8, 17.14 (MLS steps 2 and 4).
      subroutine pair_MLS_2D(ipass, i, j, drx, drz, rr2)
      include 'common.2D'
      integer ipass, i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab, wmls_i, wmls_j

      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      if (ipass .eq. 1) then
         A_MLS(1, i) = A_MLS(1, i) + Wab*pVol(j)
         A_MLS(2, i) = A_MLS(2, i) + drx*Wab*pVol(j)
         A_MLS(3, i) = A_MLS(3, i) + drz*Wab*pVol(j)
         A_MLS(4, i) = A_MLS(4, i) + drx*drx*Wab*pVol(j)
         A_MLS(5, i) = A_MLS(5, i) + drx*drz*Wab*pVol(j)
         A_MLS(6, i) = A_MLS(6, i) + drz*drz*Wab*pVol(j)
         A_MLS(1, j) = A_MLS(1, j) + Wab*pVol(i)
         A_MLS(2, j) = A_MLS(2, j) - drx*Wab*pVol(i)
         A_MLS(3, j) = A_MLS(3, j) - drz*Wab*pVol(i)
         A_MLS(4, j) = A_MLS(4, j) + drx*drx*Wab*pVol(i)
         A_MLS(5, j) = A_MLS(5, j) + drx*drz*Wab*pVol(i)
         A_MLS(6, j) = A_MLS(6, j) + drz*drz*Wab*pVol(i)
      else
         wmls_i = (beta0_MLS(i) + beta1x_MLS(i)*drx
     &        + beta1z_MLS(i)*drz)*Wab
         wmls_j = (beta0_MLS(j) - beta1x_MLS(j)*drx
     &        - beta1z_MLS(j)*drz)*Wab
         rhop_sum(i) = rhop_sum(i) + pm(j)*wmls_i
         rhop_sum(j) = rhop_sum(j) + pm(i)*wmls_j
      endif
      end
