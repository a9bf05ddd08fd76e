c     step_predictor_corrector_2D -- one predictor-corrector step
c     (explicit mid-point rule, kept in the form 2*(y + dt/2 f) - y),
c     including the periodic density update of the dynamic boundary
c     particles with its clip at rho0.  With variable dt, dt leaves the
c     routine as the size of the next step.
c     ht_FB = dt/2 of the step entry is the floating bodies' half step
c     (movingObjects_2D after the predictor and at the end).
c     Spec algorithm.md 7.1, 9.1, 17.12; floating-bodies.md 5, 6.
      subroutine step_predictor_corrector_2D
      include 'common.2D'
      integer i
      real dt_2, dt_p, dt_c

      dt_2 = 0.5*dt
      ht_FB = 0.5*dt
      dt_p = 0.
c     ---- predictor: rates at the start-of-step state ----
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

c     ---- corrector: rates at the half-step state ----
      call forces_2D
      if (ivar_dt .eq. 1) then
         call variable_time_step_2D
         dt_c = dtnew
         dt = min(dt_p, dt_c)
      endif

      do i = nb + 1, np
         rhop(i) = rhoo(i) + dt_2*rdot(i)
         TEp(i)  = TEo(i) + dt_2*TEdot(i)
      enddo
      if (i_DBCstep .eq. 1) then
         do i = 1, nb
            rhop(i) = rhoo(i) + dt_2*rdot(i)
            if (rhop(i) .lt. rho0) rhop(i) = rho0
            TEp(i)  = TEo(i) + dt_2*TEdot(i)
         enddo
      endif

      do i = nb + 1, np
         xp(i) = xo(i) + dt_2*xdot(i)
         zp(i) = zo(i) + dt_2*zdot(i)
         up(i) = uo(i) + dt_2*udot(i)
         wp(i) = wo(i) + dt_2*wdot(i)
      enddo

      do i = nb + 1, np
         rhop(i) = 2.*rhop(i) - rhoo(i)
         pVol(i) = pm(i)/rhop(i)
         TEp(i)  = 2.*TEp(i) - TEo(i)
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
      enddo
      if (i_DBCstep .eq. 1) then
         do i = 1, nb
            rhop(i) = 2.*rhop(i) - rhoo(i)
            if (rhop(i) .lt. rho0) rhop(i) = rho0
            pVol(i) = pm(i)/rhop(i)
            TEp(i)  = 2.*TEp(i) - TEo(i)
            call EoS_Tait_2D(rhop(i), p(i), cs(i))
         enddo
      endif

      do i = nb + 1, np
         xp(i) = 2.*xp(i) - xo(i)
         zp(i) = 2.*zp(i) - zo(i)
         up(i) = 2.*up(i) - uo(i)
         wp(i) = 2.*wp(i) - wo(i)
      enddo
      call movingObjects_2D(2)
      end
