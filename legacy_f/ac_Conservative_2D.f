c     ac_Conservative_2D -- the force evaluation of the conservative
c     Riemann formulation: zero the rate sums (and body sums), keep the
c     gradient sums as MUSCL slopes, visit every pair, then the XSPH
c     correction; the rates stay in the sums for
c     correct_Conservative_2D.  Spec riemann-and-corrections.md 7.2.
      subroutine ac_Conservative_2D
      include 'common.2D'
      integer i, k

      do k = 1, num_FB
         FB_Fx(k) = 0.
         FB_Fz(k) = 0.
         FB_Xfric(k) = 0.
         FB_Zfric(k) = 0.
         n_fric(k) = 0
      enddo
      do i = nbfm + 1, nb
         call ac_prepare_Conservative_2D(i)
      enddo
      do i = nstart, np
         call ac_prepare_Conservative_2D(i)
         xcor(i) = 0.
         zcor(i) = 0.
         call riemann_keep_sums_2D(i)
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
         ux(i) = eps*xcor(i)
         wx(i) = eps*zcor(i)
      enddo
      end
