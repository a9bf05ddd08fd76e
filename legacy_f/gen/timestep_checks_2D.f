      subroutine timestep_checks_2D
c     ------------------------------------------------------------------
c     Time-step checks printed by the generator (deck-format.md 5);
c     nothing is changed.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      real Cmax, Vmax, dtmax, dmin

      dmin = real(min(dx, dz), 4)
      Cmax = sqrt(B*gamma/rho0)
      Vmax = max(1.1*Cmax, Cmax)
      dtmax = CFL_number*dmin/Vmax
      write(6,*) ' Courant condition: dt_max = ', dtmax
      if (dtmax .lt. dt) then
         write(6,*) ' WARNING: dt is too big; suggested dt <= ', dtmax
      endif
      dtmax = CFL_number*dmin*dmin/(101.*1.e-6)
      write(6,*) ' viscous condition: dt_max = ', dtmax
      if (dtmax .lt. dt) then
         write(6,*) ' WARNING: dt is too big; suggested dt <= ', dtmax
      endif
      end
