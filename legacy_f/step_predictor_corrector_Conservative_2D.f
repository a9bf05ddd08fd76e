c     step_predictor_corrector_Conservative_2D -- one predictor-
c     corrector step of the conservative Riemann formulation (volume,
c     mass, momenta and V*E integrated; velocities, density, thermal
c     energy derived).  Spec riemann-and-corrections.md 7.7.
      subroutine step_predictor_corrector_Conservative_2D
      include 'common.2D'
      integer i
      real dt_2, dt_p, dt_c

      dt_2 = 0.5*dt
      ht_FB = 0.5*dt
      dt_p = 0.
      call forces_2D
      if (ivar_dt .eq. 1) then
         call variable_time_step_Conservative_2D
         dt_p = dtnew
      endif
      if (ndump .gt. 0) call dump_keep_rates_2D

      do i = nstart, np
         call riemann_save_Conservative_2D(i)
      enddo
      do i = nstart, np
         pVol(i) = pVolo(i) + dt_2*Voldot(i)
         rhoVol(i) = rhoVolo(i) + dt_2*rdot(i)
         rhop(i) = rhoVol(i)/pVol(i)
      enddo
      do i = nb + 1, np
         xp(i) = xo(i) + dt_2*xdot(i)
         zp(i) = zo(i) + dt_2*zdot(i)
         pMomx(i) = pMomxo(i) + dt_2*udot(i)
         pMomz(i) = pMomzo(i) + dt_2*wdot(i)
         up(i) = pMomx(i)/rhoVol(i)
         wp(i) = pMomz(i)/rhoVol(i)
      enddo
      do i = nstart, np
         EtotVol(i) = EtotVolo(i) + dt_2*TEdot(i)
         call riemann_state_Conservative_2D(i)
      enddo
      call movingObjects_2D(1)

      call forces_2D
      if (ivar_dt .eq. 1) then
         call variable_time_step_Conservative_2D
         dt_c = dtnew
         dt = min(dt_p, dt_c)
      endif

      do i = nstart, np
         pVol(i) = pVolo(i) + dt_2*Voldot(i)
         rhoVol(i) = rhoVolo(i) + dt_2*rdot(i)
         EtotVol(i) = EtotVolo(i) + dt_2*TEdot(i)
      enddo
      do i = nb + 1, np
         xp(i) = xo(i) + dt_2*xdot(i)
         zp(i) = zo(i) + dt_2*zdot(i)
         pMomx(i) = pMomxo(i) + dt_2*udot(i)
         pMomz(i) = pMomzo(i) + dt_2*wdot(i)
      enddo
      do i = nstart, np
         pVol(i) = 2.*pVol(i) - pVolo(i)
         rhoVol(i) = 2.*rhoVol(i) - rhoVolo(i)
         rhop(i) = rhoVol(i)/pVol(i)
      enddo
      do i = nb + 1, np
         xp(i) = 2.*xp(i) - xo(i)
         zp(i) = 2.*zp(i) - zo(i)
         pMomx(i) = 2.*pMomx(i) - pMomxo(i)
         pMomz(i) = 2.*pMomz(i) - pMomzo(i)
         up(i) = pMomx(i)/rhoVol(i)
         wp(i) = pMomz(i)/rhoVol(i)
      enddo
      do i = nstart, np
         EtotVol(i) = 2.*EtotVol(i) - EtotVolo(i)
         call riemann_state_Conservative_2D(i)
      enddo
      call movingObjects_2D(2)
      end
