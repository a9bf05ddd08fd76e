c     ac_2D -- one force evaluation: prepares p/rho**2 and zeroes the
c     accumulators, visits every neighbour pair (cell_pairs_2D) and
c     stores the rates.  The cell lists must have been built
c     (divide_2D).  Spec floating-bodies.md 1; algorithm.md 5.3, 5.6, 17.4, 17.10 (first
c     paragraph).
      subroutine ac_2D
      include 'common.2D'
      integer i, k

c     floating-body force and friction sums (floating-bodies.md 1)
      do k = 1, num_FB
         FB_Fx(k) = 0.
         FB_Fz(k) = 0.
         FB_Xfric(k) = 0.
         FB_Zfric(k) = 0.
         n_fric(k) = 0
      enddo
      do i = nbfm + 1, nb
         call ac_prepare_2D(i)
      enddo
      do i = nstart, np
         call ac_prepare_2D(i)
         if (iRiemannSolver .eq. 2) call riemann_keep_sums_2D(i)
         dudx(i) = 0.
         dudz(i) = 0.
         dwdx(i) = 0.
         dwdz(i) = 0.
         if (iSnapshot .eq. 1 .and. i_vort .eq. 1) then
            vort_a(i) = 0.
            vort_b(i) = 0.
         endif
      enddo

      call cell_pairs_2D(1)

      do i = nstart, np
         udot(i)  = ax(i)
         wdot(i)  = az(i)
         rdot(i)  = ar(i)
         ux(i)    = eps*xcor(i)
         wx(i)    = eps*zcor(i)
         TEdot(i) = aTE(i)
      enddo
      end
