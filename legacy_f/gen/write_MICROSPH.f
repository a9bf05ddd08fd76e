      subroutine write_MICROSPH
c     ------------------------------------------------------------------
c     MICROSPH (only with the Micro-SPH block; docs/microsph.md): the
c     options for the solver, one item per line, a keyword and its
c     list-directed values, in a fixed order.  viscosity and beta always
c     hold N values: viscosity defaults to the deck's viscosity value
c     for every phase (one value = every phase); beta defaults to 0 (one
c     value = the coloured phase only).  A circle region is written as
c     kind 2 with the values xc zc r 0.  Then, only when the block has
c     a geometry keyword (so that the file of any other block is as
c     before), the geometry: ceiling (1 and U, or 0 0), ncylinder, one
c     line per cylinder (xc zc r, REAL*8) and fluid_offset (sx sz,
c     REAL*8; 0 0 when not given).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, k, j, ic
      real vis(ms_nphmax), bet(ms_nphmax)

      do k = 1, ms_nph
         if (ms_nvis .eq. 0) then
            vis(k) = viscos_val
         else if (ms_nvis .eq. 1) then
            vis(k) = ms_vis(1)
         else
            vis(k) = ms_vis(k)
         endif
         if (ms_nbeta .eq. 0) then
            bet(k) = 0.
         else if (ms_nbeta .eq. 1) then
            bet(k) = 0.
            if (k .eq. ms_icol) bet(k) = ms_beta(1)
         else
            bet(k) = ms_beta(k)
         endif
      end do

      iu = 25
      call open_out(iu, 'MICROSPH')
      write(iu,*) 'nphase', ms_nph
      write(iu,*) 'coloured_phase', ms_icol
      write(iu,*) 'sigma', ms_sigma
      write(iu,*) 'eps_n', ms_epsn
      write(iu,*) 'adhesion_model', ms_iadh
      write(iu,*) 'gamma', ms_gamma
      write(iu,*) 'gravity', ms_grav(1), ms_grav(2)
      write(iu,*) 'body_force', ms_body(1), ms_body(2)
      write(iu,*) 'interface_label', ms_label(1), ms_label(2)
      write(iu,*) 'viscosity', (vis(k), k = 1, ms_nph)
      write(iu,*) 'beta', (bet(k), k = 1, ms_nph)
      write(iu,*) 'nregion', ms_nreg
      do k = 1, ms_nreg
         write(iu,*) 'region', ms_rph(k), ms_rkind(k),
     &        (ms_rval(j, k), j = 1, 4)
      end do
      if (ms_ln(15) .gt. 0 .or. ms_ln(16) .gt. 0 .or.
     &     ms_ln(17) .gt. 0) then
         ic = 0
         if (ms_ln(15) .gt. 0) ic = 1
         write(iu,*) 'ceiling', ic, ms_uceil
         write(iu,*) 'ncylinder', ms_ncyl
         do k = 1, ms_ncyl
            write(iu,*) 'cylinder', (ms_cyl(j, k), j = 1, 3)
         end do
         write(iu,*) 'fluid_offset', ms_off(1), ms_off(2)
      endif
c     only when given: the treatment and the box N dx, L dz whose sides
c     are the wall surfaces
      if (ms_ln(18) .gt. 0) write(iu,*) 'wall_treatment', ms_iwall,
     &     real(ncx*dx, 4), real(ncz*dz, 4)
      if (ms_ln(19) .gt. 0) write(iu,*) 'viscous_eta', ms_eta
      close(iu)
      end
