c     movingWedge_2D -- the sliding wedge at the end of a step: for the
c     start-of-step time t inside a table interval (t_k-1, t_k], every
c     wedge particle (nbf+1..nb, or nbf+1..nbfm with bodies) takes the
c     interpolated displacement along the slope from its IPART
c     position (x_ini, z_ini, single), with u, w = its move over the
c     current dt.
c     Outside the table nothing changes.
c     Spec floating-bodies.md 9.
      subroutine movingWedge_2D
      include 'common.2D'
      integer k, i, nlast
      real phi, xold, zold

c     with floating bodies too, the wedge is nbf+1..nbfm (the bodies
c     follow nbfm); otherwise every moving boundary particle
      nlast = nb
      if (num_FB .gt. 0) nlast = nbfm
      do k = 2, n_wedge
         if (time .gt. t_wedge(k - 1) .and. time .le. t_wedge(k)) then
            phi = (time - t_wedge(k - 1))/(t_wedge(k) - t_wedge(k - 1))
            do i = nbf + 1, nlast
               xold = xp(i)
               zold = zp(i)
               xp(i) = (x_ini(i) - d_wedge(k - 1))
     &              - phi*(d_wedge(k) - d_wedge(k - 1))
               zp(i) = z_ini(i) - (x_ini(i) - xp(i))*tan_slope
               up(i) = (xp(i) - xold)/dt
               wp(i) = (zp(i) - zold)/dt
            enddo
         endif
      enddo
      end
