c     cohesion_function -- wall adhesion and fluid cohesion (spec
c     microsph.md 3): one pass over the pairs of the force evaluation
c     (boundary-cell pass, then fluid-cell pass) adding the accelerations
c     of pair_coh_2D to ax, az, then the rates udot, wdot := ax, az.
c     Nothing to do when every beta and gamma is 0.
      subroutine cohesion_function
      include 'common.2D'
      integer i, k, iany

      iany = 0
      if (gamma_coh .ne. 0.) iany = 1
      do k = 1, nphase
         if (beta_phase(k) .ne. 0.) iany = 1
      enddo
      if (iany .eq. 0) return
      call cell_pairs_2D(8)
      do i = nb + 1, np
         udot(i) = ax(i)
         wdot(i) = az(i)
      enddo
      end
