      subroutine msph_geom_box
c     ------------------------------------------------------------------
c     Micro-SPH block: the checks of the geometry keywords that need the
c     spacing, the boundary type and the periodicity (docs/microsph.md,
c     "Deck extension"; spec microsph.md 5).  Called by box_2D once the
c     periodicity flags are read, before any particle is placed.
c       * ceiling: only with dynamic (Dalrymple) boundaries, IBC = 2,
c         and without z-periodicity;
c       * cylinder: only with IBC = 2; R >= dx; the cylinder inside the
c         box 0 .. N*dx, 0 .. L*dz (N = nint(LX/dx), L = nint(LZ/dz),
c         double comparisons, touching allowed; x-periodic boxes too);
c       * fluid_offset: |SX| <= dx and |SZ| <= dz.
c     Each error names the keyword's line.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k
      double precision xc, zc, r, x1, x2, z1, z2, xt, zt
      logical inside

      if (ms_ln(15) .gt. 0) then
         if (IBC .eq. 1) call gen_fail(ms_ln(15), 'ceiling',
     &        'a ceiling needs dynamic boundaries (BC 2, Dalrymple '//
     &        'two-layer walls); repulsive (Monaghan) boundaries, '//
     &        'BC 1, are not supported with it')
         if (i_periodicOBs(3) .eq. 1) call gen_fail(ms_ln(15),
     &        'ceiling', 'a ceiling cannot be combined with '//
     &        'z-periodicity (periodicity flags on line '//
     &        trim(fmt_int(ln_per))//')')
      endif
      if (ms_ln(18) .gt. 0 .and. ms_iwall .ge. 1) then
         if (IBC .eq. 1) call gen_fail(ms_ln(18), 'wall_treatment',
     &        'adami needs dynamic boundaries (BC 2); repulsive '//
     &        '(Monaghan) boundaries, BC 1, are not supported with it')
         if (i_periodicOBs(3) .eq. 1) call gen_fail(ms_ln(18),
     &        'wall_treatment', 'adami cannot be combined with '//
     &        'z-periodicity (periodicity flags on line '//
     &        trim(fmt_int(ln_per))//')')
         if (tan_beta .ne. 0.) call gen_fail(ms_ln(18),
     &        'wall_treatment', 'adami needs a flat floor (floor '//
     &        'inclination 0)')
      endif
      xt = ncx*dx
      zt = ncz*dz
      do k = 1, ms_ncyl
         xc = ms_cyl(1, k)
         zc = ms_cyl(2, k)
         r = ms_cyl(3, k)
         if (IBC .eq. 1) call gen_fail(ms_cln(k), 'cylinder',
     &        'a cylinder needs dynamic boundaries (BC 2, Dalrymple '//
     &        'two-layer walls); repulsive (Monaghan) boundaries, '//
     &        'BC 1, are not supported with it')
         if (.not. (r .ge. dx)) call gen_fail(ms_cln(k), 'cylinder',
     &        'R = '//trim(fmt_real(real(r)))//' must be >= dx = '//
     &        trim(fmt_real(real(dx)))//' (spacing on line '//
     &        trim(fmt_int(ln_dxdz))//')')
         x1 = xc - r
         x2 = xc + r
         z1 = zc - r
         z2 = zc + r
         inside = x1 .ge. 0.d0 .and. x2 .le. xt .and. z1 .ge. 0.d0
     &        .and. z2 .le. zt
         if (.not. inside) call gen_fail(ms_cln(k), 'cylinder',
     &        'the cylinder x = '//trim(fmt_real(real(x1)))//' .. '//
     &        trim(fmt_real(real(x2)))//', z = '//
     &        trim(fmt_real(real(z1)))//' .. '//
     &        trim(fmt_real(real(z2)))//' is not inside the box '//
     &        '0 .. N*dx = '//trim(fmt_real(real(xt)))//', 0 .. '//
     &        'L*dz = '//trim(fmt_real(real(zt)))//
     &        ' (spacing on line '//trim(fmt_int(ln_dxdz))//')')
      end do
      if (ms_ln(17) .gt. 0) then
         if (.not. (abs(ms_off(1)) .le. dx)) call gen_fail(ms_ln(17),
     &        'fluid_offset', '|SX| = '//
     &        trim(fmt_real(real(abs(ms_off(1)))))//
     &        ' must be <= dx = '//trim(fmt_real(real(dx))))
         if (.not. (abs(ms_off(2)) .le. dz)) call gen_fail(ms_ln(17),
     &        'fluid_offset', '|SZ| = '//
     &        trim(fmt_real(real(abs(ms_off(2)))))//
     &        ' must be <= dz = '//trim(fmt_real(real(dz))))
      endif
      end
