c     movingPaddle_2D -- moves the paddle particles nwavemaker_ini..
c     nwavemaker_end to their prescribed position at the start-of-step
c     time: piston (one or several frequencies), piston-flap, or the
c     linear interpolation of the prescribed-motion table.
c     Spec moving-boundaries.md 6.2-6.5.
      subroutine movingPaddle_2D
      include 'common.2D'
      integer i, j, k, k1
      real omega, tau, tau1, theta, zf, phi

      if (i_paddleType .eq. 1) then
         if (time .gt. (tw_wavem(kw) + tw_wavem(kw + 1))*0.5) then
            kw = kw + 1
            kw1 = kw + 1
         endif
         if (Nfreq .eq. 1) then
            omega = (2.*pi)/T_wavem(1)
            do i = nwavemaker_ini, nwavemaker_end
               xp(i) = x_ini(i) + A_wavem(1)*sin(omega*time)
               up(i) = (omega*A_wavem(1))*cos(omega*time)
            enddo
         else
            k = kw
            k1 = kw1
            tau = time - tw_wavem(k)
            tau1 = time - tw_wavem(k1)
            theta = tanh(tau)
            do i = nwavemaker_ini, nwavemaker_end
               xp(i) = x_ini(i) + 0.5*(
     &              ((A_wavem(k)*(1. - theta))
     &              *sin(((2.*pi)*tau)/T_wavem(k)))
     &              + ((A_wavem(k1)*(1. + theta))
     &              *sin(((2.*pi)*tau1)/T_wavem(k1))))
               up(i) = ((0.5*2.)*pi)*(
     &              (((A_wavem(k)/T_wavem(k))*(1. - theta))
     &              *cos(((2.*pi)*tau)/T_wavem(k)))
     &              + (((A_wavem(k1)/T_wavem(k1))*(1. + theta))
     &              *cos(((2.*pi)*tau1)/T_wavem(k1))))
            enddo
         endif
      else if (i_paddleType .eq. 2) then
         omega = (2.*pi)/T_wavem(1)
         do i = nwavemaker_ini, nwavemaker_end
            zf = 1. + (zp(i) - paddle_SWL)/(paddle_SWL + flap_length)
            xp(i) = X_PaddleCentre
     &           + (((zf*1.)*0.5)*stroke)*cos(omega*time)
            up(i) = -((((omega*zf)*1.)*0.5)*stroke)*sin(omega*time)
         enddo
      else
         do j = 2, nprescr
            if (time .gt. t_prescr(j - 1) .and.
     &          time .le. t_prescr(j)) then
               phi = (time - t_prescr(j - 1))
     &              /(t_prescr(j) - t_prescr(j - 1))
               do i = nwavemaker_ini, nwavemaker_end
                  xp(i) = x_prescr(j - 1)
     &                 + phi*(x_prescr(j) - x_prescr(j - 1))
                  up(i) = u_prescr(j - 1)
     &                 + phi*(u_prescr(j) - u_prescr(j - 1))
               enddo
            endif
         enddo
      endif
      end
