      subroutine beach_2D
c     ------------------------------------------------------------------
c     BEACH geometry block (spec deck-format.md 3.2, moving-boundaries.
c     md 8.6): domain, spacing, flat length, slope, periodicity (none
c     allowed), the wavemaker announcement (no left wall then), the
c     container, obstacles, wavemakers, gates, the sliding wedge
c     (wedge_2D), the floating bodies (ask_object), the two fills
c     (flat region with beta = 0, inclined region with the slope).  Boundary pressures
c     are always corrected with the last fill (particle-generation.md
c     6.2).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer j, iopt, N1
      real s

c --- C1 domain, C2 spacing, C3 flat length, C4 slope
      it = 'domain size LX, LZ'
      write(6,'(A)') ' Domain dimensions LX, LZ ?'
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
     &     'small for the domain (more than 1e6 points per side)')
      ncx = nint(vlx/dx)
      ncz = nint(vlz/dz)
      write(6,*) ' Dimension (pixels) ', ncx, 0, ncz
      if (ncx .lt. 1 .or. ncz .lt. 1)
     &     call gen_fail(ln_dxdz, trim(it), 'the domain holds less '//
     &     'than one spacing (nint(LX/dx) and nint(LZ/dz) must be '//
     &     '>= 1)')
      it = 'length of the flat part vlx1'
      write(6,'(A)') ' Length of the flat part of the domain ?'
      call deck_read('R', trim(it))
      vlx1 = dk_vr(1)
      write(6,*) vlx1
      if (vlx1 .lt. 0. .or. vlx1 .gt. vlx) call gen_fail(dk_ln(1),
     &     trim(it), 'answer '//trim(fmt_real(vlx1))//
     &     ' must lie between 0 and LX')
      vlx2 = vlx - vlx1
      it = 'slope angle beta'
      write(6,'(A)') ' Slope of the inclined part (degrees) ?'
      call deck_read('R', trim(it))
      beta_deg = dk_vr(1)
      write(6,*) beta_deg
      if (beta_deg .lt. 0. .or. beta_deg .ge. 90.)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_real(beta_deg))//' must lie in [0, 90) degrees')
      beta = beta_deg*pi/180.
      tan_beta = tan(beta)
      N1 = nint(vlx1/dx)
      s = real((ncx-N1)*dx*tan_beta, 4)
      k0r = nint(s/dz)
c     a slope reaching the top leaves the right wall short or empty
c     (accepted, as by the legacy); a one-point Monaghan wall would
c     have no normal
      if (IBC .eq. 1 .and. k0r .eq. ncz) call gen_fail(dk_ln(1),
     &     trim(it), 'the slope reaches the top of the domain at the '//
     &     'right wall (a one-point Monaghan wall has no normal)')

c --- C5 periodicity: none on a BEACH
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
      if (i_periodicOBs(1) .eq. 1) call gen_fail(dk_ln(1), trim(it),
     &     'x periodicity is not activated for the BEACH geometry '//
     &     '(legacy stop)')
      if (i_periodicOBs(3) .eq. 1) call gen_fail(dk_ln(3), trim(it),
     &     'z periodicity is not activated for the BEACH geometry '//
     &     '(legacy stop)')

c --- C6 wavemaker announcement, then the container
      call ask_flag('wavemaker will be added',
     &     ' Will a wavemaker be added (1 = yes: no left wall) ?',
     &     iopt_wavemaker)
      iopt_wm1 = iopt_wavemaker
      gen_item = 'domain size and particle spacing'
      gen_line = ln_dxdz
      if (IBC .eq. 1) then
         call beach_Monaghan_2D
      else
         call beach_Dalrymple_2D
      endif

c --- C7 obstacles, C8 wavemakers, C9 gates
      call ask_flag('add obstacle',
     &     ' Add an obstacle (1 = yes) ?', iopt_obst)
      iopt_obst1 = iopt_obst
      do while (iopt_obst .eq. 1)
         call obstacle_2D
         call ask_flag('add another obstacle',
     &        ' Add another obstacle (1 = yes) ?', iopt_obst)
      end do
      nbf = np
      iopt = iopt_wm1
      do while (iopt .eq. 1)
         call wavemaker_2D
         call ask_flag('add another wavemaker',
     &        ' Add another wavemaker (1 = yes) ?', iopt)
      end do
      call ask_flag('add gate',
     &     ' Add a gate (1 = yes) ?', iopt_gate)
      iopt_gate1 = iopt_gate
      do while (iopt_gate .eq. 1)
         call gate_2D
         call ask_flag('add another gate',
     &        ' Add another gate (1 = yes) ?', iopt_gate)
      end do

c --- C10 sliding wedge (deck-format.md 4.5), C11 floating bodies
      it = 'add sliding wedge'
      write(6,'(A)') ' Add a sliding (Raichlen) wedge (1 = yes) ?'
      call deck_read('I', trim(it))
      iopt_RaichlenWedge = dk_vi(1)
      write(6,*) iopt_RaichlenWedge
      call check_flag(iopt_RaichlenWedge, dk_ln(1), trim(it))
      if (iopt_RaichlenWedge .eq. 1 .and. iopt_wm1 .eq. 1)
     &     call gen_fail(dk_ln(1), trim(it), 'a wedge together with '//
     &     'a wavemaker: the legacy generator stops (spec '//
     &     'deck-format.md 3.2 C10, 8); answer 0 or remove the '//
     &     'wavemaker')
      if (iopt_RaichlenWedge .eq. 1 .and. tan_beta .le. 0.)
     &     call gen_fail(dk_ln(1), trim(it), 'a wedge on a slope '//
     &     'of 0 degrees: the legacy divides by tan(beta) = 0')
      if (iopt_RaichlenWedge .eq. 1) then
         call wedge_2D
      else
         iopt_RaichlenWedge = 0
      endif
      nbfm = np
      call ask_object('add floating body',
     &     ' Add a floating body (1 = yes) ?', iopt_FB)
      nb = np
      write(6,*) ' nbf = ', nbf, ' nbfm = ', nbfm, ' nb = ', nb
      if (nb .ge. nb_lim) call gen_fail(ln_dxdz,
     &     'domain size and particle spacing', 'nb = '//
     &     trim(fmt_int(nb))//' boundary particles; the solver '//
     &     'needs nb < '//trim(fmt_int(nb_lim)))

c --- C12 flat-region fill (beta = 0), C13 inclined-region fill
      i_initcond = 2
      ln_cfg = 0
      call ask_flag('water in the flat region',
     &     ' Water in the flat region (1 = yes) ?', iopt)
      if (iopt .eq. 1) then
         tan_fill = 0.
         nfill = nfill + 1
         call fill_part_2D
      endif
      call ask_flag('water in the inclined region',
     &     ' Water in the inclined region (1 = yes) ?', iopt)
      if (iopt .eq. 1) then
         tan_fill = tan_beta
         nfill = nfill + 1
         call fill_part_2D
      endif
      if (nfill .gt. 0) i_correct = 1

c --- C14 solitary wave: refused (spec deck-format.md 4.9)
      it = 'add solitary wave'
      write(6,'(A)') ' Add a solitary wave (1 = yes) ?'
      call deck_read('I', trim(it))
      iopt = dk_vi(1)
      write(6,*) iopt
      if (iopt .eq. 1) call gen_fail(dk_ln(1), trim(it),
     &     'answer 1 is not supported: the legacy solitary wave '//
     &     'uses h before it is computed (one row under the bed, '//
     &     'spec deck-format.md 4.9); answer 0')
      call check_flag(iopt, dk_ln(1), trim(it))
      write(6,*) ' np = ', np, ' (fluid ', np-nb, ')'
      if (np .eq. nb) write(6,'(A)') ' WARNING: no fluid particle'//
     &     ' was created'
c     the last top-face link of a Monaghan wedge names the particle
c     created after it (wedge_2D): there must be one
      if (IBC .eq. 1 .and. iopt_RaichlenWedge .eq. 1 .and.
     &     np .eq. wd_i2) call gen_fail(ln_dxdz,
     &     'domain size and particle spacing', 'a Monaghan wedge '//
     &     'with no particle after it: its last top-face link would '//
     &     'name particle '//trim(fmt_int(np+1))//', which does not '//
     &     'exist (spec particle-generation.md 4)')
      end
