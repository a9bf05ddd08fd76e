c     step_verlet_2D -- one Verlet step (leapfrog over two steps, with
c     an Euler "mixing" step every ndt_VerletPerform steps).  With
c     variable dt this step already uses the new dt.  Boundary
c     densities (dynamic boundaries) are updated every step, unclipped.
c     ht_FB is never set here (0): floating bodies stay frozen, their
c     particle velocities reset by the update of movingObjects_2D.
c     Spec algorithm.md 9.2, 17.13 (Verlet); floating-bodies.md 8.
      subroutine step_verlet_2D
      include 'common.2D'
      integer i, mixing
      real dt_sq2, twodt

      call forces_2D
      if (ivar_dt .eq. 1) then
         call variable_time_step_2D
         dt = dtnew
      endif
      if (ndump .gt. 0) call dump_keep_rates_2D
      dt_sq2 = 0.5*dt*dt
      twodt  = 2.*dt

      do i = nstart, np
         um1(i)   = uo(i)
         wm1(i)   = wo(i)
         xo(i)    = xp(i)
         zo(i)    = zp(i)
         uo(i)    = up(i)
         wo(i)    = wp(i)
         rhom1(i) = rhoo(i)
         rhoo(i)  = rhop(i)
         TEm1(i)  = TEo(i)
         TEo(i)   = TEp(i)
      enddo

      icount_Verlet = icount_Verlet + 1
      mixing = 0
      if (mod(icount_Verlet, ndt_VerletPerform) .eq. 0) then
         mixing = 1
         icount_Verlet = 0
      endif

      do i = nb + 1, np
         xp(i) = xo(i) + xdot(i)*dt + udot(i)*dt_sq2
         zp(i) = zo(i) + zdot(i)*dt + wdot(i)*dt_sq2
         if (mixing .eq. 0) then
            up(i) = um1(i) + twodt*udot(i)
            wp(i) = wm1(i) + twodt*wdot(i)
         else
            up(i) = uo(i) + udot(i)*dt
            wp(i) = wo(i) + wdot(i)*dt
         endif
      enddo

      do i = nstart, np
         if (mixing .eq. 0) then
            rhop(i) = rhom1(i) + twodt*rdot(i)
            pVol(i) = pm(i)/rhop(i)
            TEp(i)  = TEm1(i) + twodt*TEdot(i)
         else
            rhop(i) = rhoo(i) + dt*rdot(i)
            pVol(i) = pm(i)/rhop(i)
            TEp(i)  = TEo(i) + dt*TEdot(i)
         endif
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo
      call movingObjects_2D(2)
      end
