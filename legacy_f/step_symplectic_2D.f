c     step_symplectic_2D -- one symplectic (position-Verlet type) step:
c     half step as in the predictor-corrector, rates at the half state,
c     then the density update rho_o (2 - eps dt)/(2 + eps dt), the
c     velocity update and a position update without the XSPH term.
c     With variable dt the second time-step evaluation comes last, with
c     the sound speeds of the final state.
c     ht_FB = dt/2 of the step entry is the floating bodies' half step
c     (movingObjects_2D after the half step and before the closing
c     time step).
c     Spec algorithm.md 9.3, 17.13 (symplectic); floating-bodies.md 5,
c     6.
      subroutine step_symplectic_2D
      include 'common.2D'
      integer i
      real dt_2, dt_p, dt_c, eps_s

      dt_2 = 0.5*dt
      ht_FB = 0.5*dt
      dt_p = 0.
      call forces_2D
      if (ivar_dt .eq. 1) then
         call variable_time_step_2D
         dt_p = dtnew
      endif
      if (ndump .gt. 0) call dump_keep_rates_2D

      do i = nstart, np
         xo(i)   = xp(i)
         zo(i)   = zp(i)
         uo(i)   = up(i)
         wo(i)   = wp(i)
         po(i)   = p(i)
         rhoo(i) = rhop(i)
         TEo(i)  = TEp(i)
      enddo

      do i = nb + 1, np
         rhop(i) = rhoo(i) + dt_2*rdot(i)
         pVol(i) = pm(i)/rhop(i)
         TEp(i)  = TEo(i) + dt_2*TEdot(i)
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo

      i_DBCstep = 0
      if (IBC .eq. 2) then
         icount_DBC = icount_DBC + 1
         if (mod(icount_DBC, ndt_DBCPerform) .eq. 0) then
            i_DBCstep = 1
            icount_DBC = 0
            do i = 1, nb
               rhop(i) = rhoo(i) + dt_2*rdot(i)
               if (rhop(i) .lt. rho0) rhop(i) = rho0
               pVol(i) = pm(i)/rhop(i)
               TEp(i)  = TEo(i) + dt_2*TEdot(i)
               call EoS_Tait_2D(rhop(i), p(i), cs(i))
            enddo
         endif
      endif

      do i = nb + 1, np
         xp(i) = xo(i) + dt_2*xdot(i)
         zp(i) = zo(i) + dt_2*zdot(i)
         up(i) = uo(i) + dt_2*udot(i)
         wp(i) = wo(i) + dt_2*wdot(i)
      enddo
      call movingObjects_2D(1)

c     ---- rates at the half state ----
      call forces_2D

      do i = nb + 1, np
         eps_s   = -rdot(i)/rhop(i)
         rhop(i) = rhoo(i)*(2. - eps_s*dt)/(2. + eps_s*dt)
         pVol(i) = pm(i)/rhop(i)
         TEp(i)  = TEp(i) + dt_2*TEdot(i)
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo
      if (i_DBCstep .eq. 1) then
         do i = 1, nb
            eps_s   = -rdot(i)/rhop(i)
            rhop(i) = rhoo(i)*(2. - eps_s*dt)/(2. + eps_s*dt)
            if (rhop(i) .lt. rho0) rhop(i) = rho0
            pVol(i) = pm(i)/rhop(i)
            TEp(i)  = TEp(i) + dt_2*TEdot(i)
            call EoS_Tait_2D(rhop(i), p(i), cs(i))
         enddo
      endif

      do i = nb + 1, np
         up(i) = uo(i) + dt*udot(i)
         wp(i) = wo(i) + dt*wdot(i)
         xp(i) = xo(i) + dt_2*(uo(i) + up(i))
         zp(i) = zo(i) + dt_2*(wo(i) + wp(i))
      enddo
      call movingObjects_2D(2)

      if (ivar_dt .eq. 1) then
         call variable_time_step_2D
         dt_c = dtnew
         dt = min(dt_p, dt_c)
      endif
      end
