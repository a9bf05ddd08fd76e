      subroutine box_2D
c     ------------------------------------------------------------------
c     BOX geometry block (spec deck-format.md 3.1): box size, spacing,
c     floor inclination, periodicity, the object questions (walls,
c     obstacles, wavemakers, gates, floating bodies: ask_object),
c     the container boundaries (with the Micro-SPH ceiling and
c     cylinders, docs/microsph.md) and the initial
c     fluid configuration (deck-format.md 4.7).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer j, L
      real s

c --- B1 box size, B2 spacing
      it = 'box size LX, LZ'
      write(6,'(A)') ' Box dimensions LX, LZ ?'
      call deck_read('RR', trim(it))
      vlx = dk_vr(1)
      vlz = dk_vr(2)
      ln_box = dk_ln(1)
      write(6,*) vlx, vlz
      if (vlx .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'LX = '//trim(fmt_real(vlx))//' must be > 0')
      if (vlz .le. 0.) call gen_fail(dk_ln(2), trim(it),
     &     'LZ = '//trim(fmt_real(vlz))//' must be > 0')
      vly = 0.
      if (i_msph .eq. 1) call msph_regions_box
      it = 'particle spacing dx, dz'
      write(6,'(A)') ' Particle spacing dx, dz ?'
      call deck_read('DD', trim(it))
      dx = dk_vd(1)
      dz = dk_vd(2)
      ln_dxdz = dk_ln(1)
      write(6,*) dx, dz
      if (dx .le. 0.d0) call gen_fail(dk_ln(1), trim(it),
     &     'dx must be > 0')
      if (dz .le. 0.d0) call gen_fail(dk_ln(2), trim(it),
     &     'dz must be > 0')
      dy = 0.d0
      if (vlx/dx .gt. 1.d6 .or. vlz/dz .gt. 1.d6)
     &     call gen_fail(ln_dxdz, trim(it), 'the spacing is far too '//
     &     'small for the box (more than 1e6 points per side)')
      ncx = nint(vlx/dx)
      ncz = nint(vlz/dz)
      write(6,*) ' Dimension (pixels) ', ncx, 0, ncz
      if (ncx .lt. 1 .or. ncz .lt. 1)
     &     call gen_fail(ln_dxdz, trim(it), 'the box holds less '//
     &     'than one spacing (nint(LX/dx) and nint(LZ/dz) must be '//
     &     '>= 1)')

c --- B3 floor inclination
      it = 'floor inclination beta'
      write(6,'(A)') ' Inclination of the floor in x (degrees) ?'
      call deck_read('R', trim(it))
      beta_deg = dk_vr(1)
      write(6,*) beta_deg
      if (abs(beta_deg) .ge. 90.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(beta_deg))//
     &     ' must lie strictly between -90 and 90 degrees')
      beta = beta_deg*pi/180.
      tan_beta = tan(beta)
c     first row of the right wall (particle-generation.md 3)
      s = real(ncx*dx*tan_beta, 4)
      k0r = nint(s/dz)
      L = ncz
      if (k0r .ge. L) call gen_fail(dk_ln(1), trim(it),
     &     'the inclined floor reaches the top of the box at the '//
     &     'right wall (right wall would have fewer than 2 points)')

c --- B4 periodicity
      it = 'periodicity flags x, y, z'
      write(6,'(A)') ' Periodic boundaries in x, y, z (1 = yes) ?'
      call deck_read('III', trim(it))
      ln_per = dk_ln(1)
      do j = 1, 3
         i_periodicOBs(j) = dk_vi(j)
      end do
      write(6,*) (i_periodicOBs(j), j = 1, 3)
      do j = 1, 3
         if (i_periodicOBs(j) .ne. 0 .and. i_periodicOBs(j) .ne. 1)
     &        call gen_fail(dk_ln(j), trim(it), 'flag '//
     &        trim(fmt_int(j))//' = '//
     &        trim(fmt_int(i_periodicOBs(j)))//
     &        ' is not 0 or 1 (legacy stop)')
      end do
      if (i_msph .eq. 1) call msph_geom_box

c --- container boundaries, then the Micro-SPH ceiling and cylinders
      gen_item = 'box size and particle spacing'
      gen_line = ln_dxdz
      if (IBC .eq. 1) then
         call boundary_Monaghan_2D
      else
         call boundary_Dalrymple_2D
      endif
      call boundary_ceiling_2D
      call boundary_cylinder_2D
      call boundary_wall_layers_2D

c --- B5 .. B9 objects (moving-boundaries.md 8): walls, obstacles,
c     wavemakers, gates, floating bodies (deck-format.md 4.6)
      tan_fill = tan_beta
      call ask_flag('add interior wall',
     &     ' Add an interior wall (1 = yes) ?', iopt_wall)
      do while (iopt_wall .eq. 1)
         call wall_2D
         call ask_flag('add another wall',
     &        ' Add another wall (1 = yes) ?', iopt_wall)
      end do
      nbf = np
      call ask_flag('add obstacle',
     &     ' Add an obstacle (1 = yes) ?', iopt_obst)
      iopt_obst1 = iopt_obst
      do while (iopt_obst .eq. 1)
         call obstacle_2D
         call ask_flag('add another obstacle',
     &        ' Add another obstacle (1 = yes) ?', iopt_obst)
      end do
      nbf = np
      call ask_flag('add wavemaker',
     &     ' Add a wavemaker (1 = yes) ?', iopt_wavemaker)
      iopt_wm1 = iopt_wavemaker
      do while (iopt_wavemaker .eq. 1)
         call wavemaker_2D
         call ask_flag('add another wavemaker',
     &        ' Add another wavemaker (1 = yes) ?', iopt_wavemaker)
      end do
      call ask_flag('add gate',
     &     ' Add a gate (1 = yes) ?', iopt_gate)
      iopt_gate1 = iopt_gate
      do while (iopt_gate .eq. 1)
         call gate_2D
         call ask_flag('add another gate',
     &        ' Add another gate (1 = yes) ?', iopt_gate)
      end do
      nbfm = np
      call ask_object('add floating body',
     &     ' Add a floating body (1 = yes) ?', iopt_FB)
      nb = np
      iopt_RaichlenWedge = 0
      write(6,*) ' nbf = ', nbf, ' nbfm = ', nbfm, ' nb = ', nb
      if (nb .ge. nb_lim) call gen_fail(ln_dxdz,
     &     'box size and particle spacing', 'nb = '//
     &     trim(fmt_int(nb))//' boundary particles; the solver '//
     &     'needs nb < '//trim(fmt_int(nb_lim)))

c --- B10 initial fluid configuration
      it = 'initial fluid configuration'
      write(6,'(A)') ' Initial fluid: 1 = list of particles, '//
     &     '2 = rectangular fill, 3 = drop'
      call deck_read('I', trim(it))
      i_initcond = dk_vi(1)
      ln_cfg = dk_ln(1)
      write(6,*) i_initcond
      if (i_initcond .eq. 1) then
         call fill_list_2D
      else if (i_initcond .eq. 2) then
         it = 'correct boundary pressure'
         write(6,'(A)') ' Correct the pressure at the boundaries '//
     &        '(1 = yes) ?'
         call deck_read('I', trim(it))
         i_correct = dk_vi(1)
         write(6,*) i_correct
         call check_flag(i_correct, dk_ln(1), trim(it))
 10      continue
         nfill = nfill + 1
         call fill_part_2D
         it = 'fill another region'
         write(6,'(A)') ' Fill another region (1 = yes) ?'
         call deck_read('I', trim(it))
         j = dk_vi(1)
         write(6,*) j
         call check_flag(j, dk_ln(1), trim(it))
         if (j .eq. 1) goto 10
      else if (i_initcond .eq. 3) then
         call fill_drop_2D
      else
         call gen_fail(dk_ln(1), trim(it), 'answer '//
     &        trim(fmt_int(i_initcond))//' is not one of 1, 2, 3 '//
     &        '(legacy stop)')
      endif
      if (ms_ncyl .gt. 0) write(6,*) ' fluid particles left out '//
     &     'inside the cylinders: ', ms_nexcl
      write(6,*) ' np = ', np, ' (fluid ', np-nb, ')'
      if (np .eq. nb) write(6,'(A)') ' WARNING: no fluid particle'//
     &     ' was created'
      end
