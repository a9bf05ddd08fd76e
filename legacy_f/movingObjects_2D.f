c     movingObjects_2D -- the moving objects of a step.  The end-of-step
c     call (i_half = 2): the gate, then the paddle (and with repulsive
c     boundaries the normals of all moving particles after a paddle
c     move), then the sliding wedge.  Both calls (i_half = 1 after the
c     predictor / half-step positions, 2 at the end): the rigid-body
c     update of the floating bodies, only when the main-loop step
c     counter itime (not yet incremented for this step) is positive.
c     t is the start-of-step time.
c     Spec moving-boundaries.md 5, 6.6; floating-bodies.md 6, 9;
c     algorithm.md 13, 17.12-17.13.
      subroutine movingObjects_2D(i_half)
      include 'common.2D'
      integer i_half

      if (i_half .eq. 2) then
         if (iopt_gate .eq. 1) call movingGate_2D
         if (iopt_wavemaker .eq. 1) then
            call movingPaddle_2D
            if (IBC .eq. 1) call updateNormals_2D(nbf + 1, nb)
         endif
         if (iopt_RaichlenWedge .eq. 1) call movingWedge_2D
      endif
      if (num_FB .gt. 0 .and. itime .gt. 0) call rigid_body_motion_2D
      end
