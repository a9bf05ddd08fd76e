c     step_symplectic_Conservative_2D -- one symplectic step of the
c     conservative Riemann formulation (volume, mass, momenta and V*E
c     integrated; velocities, density, thermal energy derived).  Spec
c     riemann-and-corrections.md 7.8.
      subroutine step_symplectic_Conservative_2D
      include 'common.2D'
      integer i
      real dt_2, dt_p, dt_c, eps_s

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

      do i = nstart, np
         eps_s = Voldot(i)/pVol(i)
         pVol(i) = (pVolo(i)*(2. + eps_s*dt))/(2. - eps_s*dt)
         rhoVol(i) = (rhoVolo(i)*(2.*rhoVol(i) + rdot(i)*dt))
     &        /(2.*rhoVol(i) - rdot(i)*dt)
         rhop(i) = rhoVol(i)/pVol(i)
      enddo
      do i = nb + 1, np
         pMomx(i) = pMomxo(i) + dt*udot(i)
         pMomz(i) = pMomzo(i) + dt*wdot(i)
         up(i) = pMomx(i)/rhoVol(i)
         wp(i) = pMomz(i)/rhoVol(i)
         xp(i) = xo(i) + dt_2*(uo(i) + up(i))
         zp(i) = zo(i) + dt_2*(wo(i) + wp(i))
      enddo
      do i = nstart, np
         EtotVol(i) = EtotVol(i) + dt_2*TEdot(i)
         call riemann_state_Conservative_2D(i)
      enddo
      call movingObjects_2D(2)

      if (ivar_dt .eq. 1) then
         call variable_time_step_Conservative_2D
         dt_c = dtnew
         dt = min(dt_p, dt_c)
      endif
      end
