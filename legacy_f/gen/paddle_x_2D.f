      double precision function paddle_x_2D(iw, z)
c     ------------------------------------------------------------------
c     Paddle x at height z of wavemaker iw (spec moving-boundaries.md
c     8.3): piston X_c; prescribed x_start (the first x of the motion
c     file); piston-flap X_c + 0.5 (1 + (z - SWL)/(L_f + SWL)) stroke,
c     the denominator a single sum, the rest double.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iw
      double precision z

      if (wm_type(iw) .eq. 2) then
         paddle_x_2D = wm_xc(iw) + 0.5*(1. + (z - wm_swl(iw))/
     &        (wm_flap(iw) + wm_swl(iw)))*wm_str(iw)
      else if (wm_type(iw) .eq. 3) then
         paddle_x_2D = wm_xf(iw)
      else
         paddle_x_2D = wm_xc(iw)
      endif
      end
