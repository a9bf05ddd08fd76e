c     densityFilter_MLS_2D -- first-order moving-least-squares density
c     filter of the fluid particles, on the cell lists of the last
c     force evaluation and the current positions.  The volumes are not
c     refreshed afterwards (legacy behaviour).
c     Spec algorithm.md 8, 17.14 (MLS steps 1-5).
      subroutine densityFilter_MLS_2D
      include 'common.2D'
      integer i, k
      real amat(3, 3), a11

      do i = nb + 1, np
         pVol(i) = pm(i)/rhop(i)
         do k = 1, 6
            A_MLS(k, i) = 0.
         enddo
         rhop_sum(i) = 0.
      enddo

      call cell_pairs_2D(3)

      do i = nb + 1, np
         A_MLS(1, i) = A_MLS(1, i) + adh*pm(i)/rhop(i)
         a11 = A_MLS(1, i)
         amat(1, 1) = A_MLS(1, i)
         amat(1, 2) = A_MLS(2, i)
         amat(1, 3) = A_MLS(3, i)
         amat(2, 2) = A_MLS(4, i)
         amat(2, 3) = A_MLS(5, i)
         amat(3, 3) = A_MLS(6, i)
         amat(2, 1) = amat(1, 2)
         amat(3, 1) = amat(1, 3)
         amat(3, 2) = amat(2, 3)
         call LU_decomposition_2D(amat, a11, i, beta0_MLS(i),
     &        beta1x_MLS(i), beta1z_MLS(i))
      enddo

      call cell_pairs_2D(4)

      do i = nb + 1, np
         rhop_sum(i) = rhop_sum(i) + beta0_MLS(i)*adh*pm(i)
         rhop(i) = rhop_sum(i)
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo
      end
