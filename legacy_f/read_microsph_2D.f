c     read_microsph_2D -- the Micro-SPH options of the run folder's
c     MICROSPH file (written by the generator from the deck's MICRO-SPH
c     block; docs/microsph.md): one item per line, a keyword and its
c     list-directed values, in a fixed order.  Without the file the run
c     is a legacy run (i_microsph = 0).  Bad values stop with a message
c     naming the line and item.  Also sets the derived adhesion and
c     time-step constants (spec microsph.md 3, 4).
      subroutine read_microsph_2D
      include 'common.2D'
      character*256 line
      character*24 key
      integer ios, nl, k, j
      real v(6), pi_s, vmax

      i_microsph = 0
      i_visc_phases = 0
      visc_pair = viscos_val
      open(17, file = 'MICROSPH', status = 'old', iostat = ios)
      if (ios .ne. 0) return
      i_microsph = 1
      nl = 0
      call msph_line_2D(nl, line, 'nphase')
      read(line, *, iostat = ios) key, nphase
      call msph_check_2D(ios, key, 'nphase', nl, line)
      if (nphase .lt. 1 .or. nphase .gt. nphase_max)
     &     call error_2D('MICROSPH', nl, 'nphase', 'must lie in 1..8')
      call msph_line_2D(nl, line, 'coloured_phase')
      read(line, *, iostat = ios) key, icolour_phase
      call msph_check_2D(ios, key, 'coloured_phase', nl, line)
      if (icolour_phase .lt. 1 .or. icolour_phase .gt. nphase)
     &     call error_2D('MICROSPH', nl, 'coloured_phase',
     &     'must lie in 1..nphase')
      call msph_line_2D(nl, line, 'sigma')
      read(line, *, iostat = ios) key, sigma_st
      call msph_check_2D(ios, key, 'sigma', nl, line)
      if (.not. (sigma_st .ge. 0.)) call error_2D('MICROSPH', nl,
     &     'sigma', 'must not be negative')
      call msph_line_2D(nl, line, 'eps_n')
      read(line, *, iostat = ios) key, eps_n
      call msph_check_2D(ios, key, 'eps_n', nl, line)
      if (.not. (eps_n .gt. 0.)) call error_2D('MICROSPH', nl,
     &     'eps_n', 'must be positive')
      call msph_line_2D(nl, line, 'adhesion_model')
      read(line, *, iostat = ios) key, i_adhesion_model
      call msph_check_2D(ios, key, 'adhesion_model', nl, line)
      if (i_adhesion_model .ne. 1 .and. i_adhesion_model .ne. 2)
     &     call error_2D('MICROSPH', nl, 'adhesion_model',
     &     'must be 1 or 2')
      call msph_line_2D(nl, line, 'gamma')
      read(line, *, iostat = ios) key, gamma_coh
      call msph_check_2D(ios, key, 'gamma', nl, line)
      if (.not. (gamma_coh .ge. 0.)) call error_2D('MICROSPH', nl,
     &     'gamma', 'must not be negative')
      call msph_line_2D(nl, line, 'gravity')
      read(line, *, iostat = ios) key, grx, grz
      call msph_check_2D(ios, key, 'gravity', nl, line)
      call msph_line_2D(nl, line, 'body_force')
      read(line, *, iostat = ios) key, body_fx, body_fz
      call msph_check_2D(ios, key, 'body_force', nl, line)
      call msph_line_2D(nl, line, 'interface_label')
      read(line, *, iostat = ios) key, clabel_min, clabel_max
      call msph_check_2D(ios, key, 'interface_label', nl, line)
      call msph_line_2D(nl, line, 'viscosity')
      read(line, *, iostat = ios) key, (visc_phase(k), k = 1, nphase)
      call msph_check_2D(ios, key, 'viscosity', nl, line)
      call msph_line_2D(nl, line, 'beta')
      read(line, *, iostat = ios) key, (beta_phase(k), k = 1, nphase)
      call msph_check_2D(ios, key, 'beta', nl, line)
      do k = 1, nphase
         if (.not. (visc_phase(k) .ge. 0.)) call error_2D('MICROSPH',
     &        nl - 1, 'viscosity', 'must not be negative')
         if (.not. (beta_phase(k) .ge. 0.)) call error_2D('MICROSPH',
     &        nl, 'beta', 'must not be negative')
         if (visc_phase(k) .ne. visc_phase(1)) i_visc_phases = 1
      enddo
      call msph_line_2D(nl, line, 'nregion')
      read(line, *, iostat = ios) key, nregion
      call msph_check_2D(ios, key, 'nregion', nl, line)
      if (nregion .lt. 0 .or. nregion .gt. nregion_max)
     &     call error_2D('MICROSPH', nl, 'nregion', 'must lie in 0..32')
      do k = 1, nregion
         call msph_line_2D(nl, line, 'region')
         read(line, *, iostat = ios) key, iregion_phase(k),
     &        iregion_kind(k), (v(j), j = 1, 4)
         call msph_check_2D(ios, key, 'region', nl, line)
         if (iregion_phase(k) .lt. 1 .or. iregion_phase(k) .gt. nphase)
     &        call error_2D('MICROSPH', nl, 'region phase',
     &        'must lie in 1..nphase')
         if (iregion_kind(k) .ne. 1 .and. iregion_kind(k) .ne. 2)
     &        call error_2D('MICROSPH', nl, 'region kind',
     &        'must be 1 (rectangle) or 2 (circle)')
         do j = 1, 4
            region_val(j, k) = v(j)
         enddo
         iregion_line(k) = nl
      enddo
c     the geometry lines that may follow (ceiling, ncylinder, cylinder,
c     fluid_offset) describe what the generator put into IPART; the
c     wall treatment reads the ceiling flag, the cylinders and its own
c     last line (docs/microsph.md "Wall treatment")
      i_wall = 0
      i_wall_top = 0
      n_wall_cyl = 0
      visc_eta = 0.
 40   read(17, '(a)', iostat = ios) line
      if (ios .ne. 0) goto 50
      nl = nl + 1
      read(line, *, iostat = ios) key
      if (ios .ne. 0) goto 40
      if (key .eq. 'ceiling') then
         read(line, *, iostat = ios) key, k, v(1)
         call msph_check_2D(ios, key, 'ceiling', nl, line)
         if (k .eq. 1) i_wall_top = 1
      else if (key .eq. 'cylinder') then
         read(line, *, iostat = ios) key, (v(j), j = 1, 3)
         call msph_check_2D(ios, key, 'cylinder', nl, line)
         if (n_wall_cyl .ge. nphase_max) call error_2D('MICROSPH',
     &        nl, 'cylinder', 'more than 8 cylinders')
         n_wall_cyl = n_wall_cyl + 1
         wall_cx(n_wall_cyl) = v(1)
         wall_cz(n_wall_cyl) = v(2)
         wall_cr(n_wall_cyl) = v(3)
      else if (key .eq. 'viscous_eta') then
         read(line, *, iostat = ios) key, visc_eta
         call msph_check_2D(ios, key, 'viscous_eta', nl, line)
         if (.not. (visc_eta .gt. 0. .and. visc_eta .le. 1.))
     &        call error_2D('MICROSPH', nl, 'viscous_eta',
     &        'must lie in (0, 1]')
      else if (key .eq. 'wall_treatment') then
         read(line, *, iostat = ios) key, i_wall, v(1), v(2)
         call msph_check_2D(ios, key, 'wall_treatment', nl, line)
         if (i_wall .lt. 0 .or. i_wall .gt. 2) call error_2D(
     &        'MICROSPH', nl, 'wall_treatment', 'must lie in 0..2')
         wall_xw = v(1)
         wall_zw = v(2)
      endif
      goto 40
 50   continue
      close(17)
      if (IBC .eq. 1 .and. grz .eq. 0.) call error_2D('MICROSPH', 7,
     &     'gravity', 'repulsive (Monaghan) boundaries need g_z /= 0')

c     derived constants: adhesion support H = 2h, kernel factors, the
c     capillary and viscous time-step limits
      pi_s = 4.*atan(1.)
      h_adh = 2.*h
      adh_c1 = 0.007/(h_adh*h_adh)
      adh_c2 = (32./pi_s)/(h_adh*h_adh*h_adh)
      dt_capillary = 0.
      if (sigma_st .gt. 0.)
     &     dt_capillary = 0.25*sqrt(rho0*h*h*h/(2.*pi_s*sigma_st))
      vmax = 0.
      do k = 1, nphase
         if (visc_phase(k) .gt. vmax) vmax = visc_phase(k)
      enddo
      dt_viscous = 0.
      if (i_viscos .ge. 2 .and. vmax .gt. 0.)
     &     dt_viscous = 0.125*h*h/vmax
      visc_pair = visc_phase(1)
      end
