      subroutine boundary_pressure_2D
c     ------------------------------------------------------------------
c     Density, pressure and mass of the boundary particles 1..nb
c     (particle-generation.md 6.2).  Without correction rho = rho0.
c     With the correction (rectangular fill, answer 1) a boundary
c     particle inside the recalculated box of the LAST fill region
c     (inclusive double comparisons) gets the hydrostatic density below
c     that region's Z2.  Then p = B*((rho/rho0)**gamma - 1) and, with
c     dr = dx*dz rounded to single, m = 0.5*rho*dr (Dalrymple) or
c     rho*dr (Monaghan), all single.  Velocities are 0, but u = U on
c     the Micro-SPH ceiling ms_ic1..ms_ic2, docs/microsph.md).
c     Floating-body particles nbfm+1..nb keep the rigid-body velocity
c     of their creation and have m = rho*dr with both BCs (6.2).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i, ncorr
      logical wl
      real dr, pdum, mdum
      double precision x, z

      dr = real(dx*dz, 4)
      ncorr = 0
      do i = 1, nb
         if (i .le. nbfm) then
            up(i) = 0.
            wp(i) = 0.
         endif
         if (i .ge. ms_ic1 .and. i .le. ms_ic2) up(i) = ms_uceil
c        wall_treatment walls: those above the ceiling line, over the
c        box, are the lid
         wl = i .ge. ms_iw1 .and. i .le. ms_iw2
         if (wl .and. ms_ln(15) .gt. 0 .and. zp(i) .gt. ncz*dz .and.
     &        xp(i) .ge. 0.d0 .and. xp(i) .le. ncx*dx) up(i) = ms_uceil
         rhop(i) = rho0
         x = xp(i)
         z = zp(i)
         if (i_initcond .eq. 2 .and. i_correct .eq. 1) then
            if (x .ge. fX1 .and. x .le. fX2 .and.
     &          z .ge. fZ1 .and. z .le. fZ2) then
               call hydrostatic_2D(z, fZ2, rhop(i), pdum, mdum)
               ncorr = ncorr + 1
            endif
         endif
         pp(i) = B*((rhop(i)/rho0)**gamma - 1.)
         if (wl) then
c           a cell dx dz / m^2 (boundary_wall_layers_2D)
            if (lattice .eq. 2) then
               pm(i) = 0.25*rhop(i)*dr
            else
               pm(i) = rhop(i)*dr
            endif
         else if (IBC .eq. 1 .or. i .gt. nbfm) then
            pm(i) = rhop(i)*dr
         else
            pm(i) = 0.5*rhop(i)*dr
         endif
      end do
      if (i_initcond .eq. 2 .and. i_correct .eq. 1)
     &     write(6,*) ' boundary pressure corrected for ', ncorr,
     &     ' particles'
      end
