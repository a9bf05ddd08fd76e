c     movingObjects_2D -- the moving objects at the end of a step
c     (i_half = 2): the gate, then the paddle (and with repulsive
c     boundaries the normals of all moving particles after a paddle
c     move).  The first-half call (i_half = 1, after the predictor
c     positions) moves only floating bodies, which legacy_f does not
c     have: it does nothing.  t is the start-of-step time.
c     Spec moving-boundaries.md 5, 6.6; algorithm.md 13, 17.12-17.13.
      subroutine movingObjects_2D(i_half)
      include 'common.2D'
      integer i_half

      if (i_half .ne. 2) return
      if (iopt_gate .eq. 1) call movingGate_2D
      if (iopt_wavemaker .eq. 1) then
         call movingPaddle_2D
         if (IBC .eq. 1) call updateNormals_2D(nbf + 1, nb)
      endif
      end
