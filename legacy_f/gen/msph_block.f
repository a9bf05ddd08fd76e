      subroutine msph_block
c     ------------------------------------------------------------------
c     The optional Micro-SPH block at the start of the deck
c     (docs/microsph.md, "Deck extension"; spec microsph.md 5):
c
c       MICRO-SPH                  first non-blank line, first word
c       keyword values [comment]   one option per line
c       END MICRO-SPH              first two words
c
c     Without it (the first non-blank line starts with anything else)
c     the lines looked at are given back to the deck reader, which then
c     reads the legacy deck exactly as before: blank lines before the
c     first answer and the end of the input keep their legacy meaning.
c     Inside the block, blank lines and lines starting with '#' or '!'
c     are ignored; keywords are case-insensitive and each is allowed
c     once, except region (at most ms_nregmax) and cylinder (at most
c     ms_ncylmax).  After END MICRO-SPH the checks that need the number
c     of phases are made, then rho0 and the hydrostatic gravity g_hyd
c     are set.  The regions are checked against the box in
c     msph_regions_box, once the box size is read; the geometry
c     (ceiling, cylinder, fluid_offset) in msph_geom_box, once the
c     spacing and the periodicity are read.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer nblank, ist, iend, ist2, iend2, kw, k, n, lw
      character*16 keys(ms_nkey)
      character*16 it
      character*80 hint
      character*1 c
      real v
      data keys /'phases', 'coloured_phase', 'sigma', 'eps_n',
     &     'adhesion_model', 'beta', 'gamma', 'viscosity', 'rho0',
     &     'c0', 'gravity', 'body_force', 'interface_label', 'region',
     &     'ceiling', 'cylinder', 'fluid_offset', 'wall_treatment',
     &     'viscous_eta'/

c --- the first non-blank line: is it MICRO-SPH ?
      nblank = 0
 10   call deck_nextline('start option')
      call msph_skipbl
      if (dk_pos .gt. dk_len) then
c        a blank line: for the legacy reader it only continues the
c        first answer, but a cut one is an error (as in deck_read)
         if (dk_trunc) call gen_fail(dk_lineno, 'start option',
     &        'line longer than '//trim(fmt_int(len_dk))//
     &        ' characters and the answer is not complete')
         nblank = nblank + 1
         goto 10
      endif
      call msph_word(ist, iend)
      if (.not. msph_eq(dk_line(ist:iend), 'MICRO-SPH')) then
c        a legacy deck: give the lines back (blank lines as one)
         dk_save = dk_line
         dk_savlen = dk_len
         dk_savtr = dk_trunc
         if (nblank .gt. 0) then
            dk_replay = 2
         else
            dk_replay = 1
         endif
         dk_lineno = dk_lineno - dk_replay
         dk_pos = 1
         return
      endif
      i_msph = 1
      ms_ln_open = dk_lineno
      write(6,'(A)') ' Micro-SPH block (docs/microsph.md)'

c --- the option lines, up to END MICRO-SPH
 20   continue
      hint = ' '
      do k = 1, dk_len - 1
         if (dk_line(k:k) .eq. char(13) .and.
     &        dk_line(k+1:dk_len) .ne. ' ') hint = '; the deck seems '//
     &        'to use CR-only line ends: convert them to LF or CRLF'
      end do
      dk_eofok = .true.
      call deck_nextline('Micro-SPH block')
      dk_eofok = .false.
      if (dk_eof) call gen_fail(dk_lineno+1, 'Micro-SPH block',
     &     'end of input inside the block opened on line '//
     &     trim(fmt_int(ms_ln_open))//': END MICRO-SPH is missing'//
     &     trim(hint))
      call msph_skipbl
      if (dk_pos .gt. dk_len) goto 20
      c = dk_line(dk_pos:dk_pos)
      if (c .eq. '#' .or. c .eq. '!') goto 20
      if (dk_trunc) call gen_fail(dk_lineno, 'Micro-SPH block',
     &     'line longer than '//trim(fmt_int(len_dk))//' characters')
      call msph_word(ist, iend)
      if (msph_eq(dk_line(ist:iend), 'END')) then
         call msph_word(ist2, iend2)
         if (msph_eq(dk_line(ist2:iend2), 'MICRO-SPH')) goto 30
         call gen_fail(dk_lineno, 'Micro-SPH block', '''END'' must '//
     &        'be followed by MICRO-SPH (END MICRO-SPH closes the '//
     &        'block)')
      endif
      kw = 0
      do k = 1, ms_nkey
         lw = len_trim(keys(k))
         if (msph_eq(dk_line(ist:iend), keys(k)(1:lw))) kw = k
      end do
      if (kw .eq. 0) then
         hint = ' '
         if (msph_isnum(dk_line(ist:iend))) hint = '; a number: is '//
     &        'END MICRO-SPH missing before the legacy answers?'
         lw = iend - ist + 1
         if (lw .gt. 40) lw = 40
         call gen_fail(dk_lineno, 'Micro-SPH block', 'unknown '//
     &        'keyword '''//dk_line(ist:ist+lw-1)//''' (known: '//
     &        'phases, coloured_phase, sigma, eps_n, adhesion_model, '//
     &        'beta, gamma, viscosity, rho0, c0, gravity, '//
     &        'body_force, interface_label, region, ceiling, '//
     &        'cylinder, fluid_offset, wall_treatment, '//
     &        'viscous_eta)'//trim(hint))
      endif
      it = keys(kw)
      if (kw .ne. 14 .and. kw .ne. 16 .and. ms_ln(kw) .gt. 0)
     &     call gen_fail(dk_lineno, trim(it), 'given twice (first '//
     &     'on line '//trim(fmt_int(ms_ln(kw)))//')')
      if (ms_ln(kw) .eq. 0) ms_ln(kw) = dk_lineno

      if (kw .eq. 1) then
         call msph_vals('I', 1, 1, trim(it), n)
         ms_nph = dk_vi(1)
         if (ms_nph .lt. 1 .or. ms_nph .gt. ms_nphmax)
     &        call gen_fail(dk_lineno, trim(it), 'N = '//
     &        trim(fmt_int(ms_nph))//' must lie in 1..'//
     &        trim(fmt_int(ms_nphmax)))
      else if (kw .eq. 2) then
         call msph_vals('I', 1, 1, trim(it), n)
         ms_icol = dk_vi(1)
         if (ms_icol .lt. 1) call gen_fail(dk_lineno, trim(it),
     &        'P = '//trim(fmt_int(ms_icol))//' must be >= 1 (a '//
     &        'fluid phase)')
      else if (kw .eq. 3) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_sigma = dk_vr(1)
         if (ms_sigma .lt. 0.) call gen_fail(dk_lineno, trim(it),
     &        'sigma = '//trim(fmt_real(ms_sigma))//' must be >= 0')
      else if (kw .eq. 4) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_epsn = dk_vr(1)
         if (ms_epsn .le. 0.) call gen_fail(dk_lineno, trim(it),
     &        'eps_n = '//trim(fmt_real(ms_epsn))//' must be > 0')
      else if (kw .eq. 5) then
         call msph_vals('I', 1, 1, trim(it), n)
         ms_iadh = dk_vi(1)
         if (ms_iadh .ne. 1 .and. ms_iadh .ne. 2)
     &        call gen_fail(dk_lineno, trim(it), 'model '//
     &        trim(fmt_int(ms_iadh))//' is not 1 (fourth-root '//
     &        'kernel) or 2 (Lennard-Jones-like kernel)')
      else if (kw .eq. 6) then
         call msph_phase_vals(trim(it), ms_beta, ms_nbeta, .false.)
      else if (kw .eq. 7) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_gamma = dk_vr(1)
         if (ms_gamma .lt. 0.) call gen_fail(dk_lineno, trim(it),
     &        'gamma = '//trim(fmt_real(ms_gamma))//' must be >= 0')
      else if (kw .eq. 8) then
         call msph_phase_vals(trim(it), ms_vis, ms_nvis, .false.)
      else if (kw .eq. 9) then
         call msph_phase_vals(trim(it), ms_rho, ms_nrho, .true.)
      else if (kw .eq. 10) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_c0 = dk_vr(1)
         if (ms_c0 .le. 0.) call gen_fail(dk_lineno, trim(it),
     &        'c0 = '//trim(fmt_real(ms_c0))//' must be > 0')
      else if (kw .eq. 11) then
         call msph_vals('R', 2, 2, trim(it), n)
         ms_grav(1) = dk_vr(1)
         ms_grav(2) = dk_vr(2)
         if (ms_grav(2) .gt. 0.) call gen_fail(dk_lineno, trim(it),
     &        'gz = '//trim(fmt_real(ms_grav(2)))//' points upwards: '//
     &        'the hydrostatic initialisation takes -gz as the '//
     &        'gravity, so gz must be <= 0')
      else if (kw .eq. 12) then
         call msph_vals('R', 2, 2, trim(it), n)
         ms_body(1) = dk_vr(1)
         ms_body(2) = dk_vr(2)
      else if (kw .eq. 13) then
         call msph_vals('R', 2, 2, trim(it), n)
         ms_label(1) = dk_vr(1)
         ms_label(2) = dk_vr(2)
         if (.not. (ms_label(1) .ge. 0. .and.
     &        ms_label(1) .lt. ms_label(2) .and. ms_label(2) .le. 2.))
     &        call gen_fail(dk_lineno, trim(it), 'cmin = '//
     &        trim(fmt_real(ms_label(1)))//', cmax = '//
     &        trim(fmt_real(ms_label(2)))//': the colour interval '//
     &        'must satisfy 0 <= cmin < cmax <= 2')
      else if (kw .eq. 15) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_uceil = dk_vr(1)
      else if (kw .eq. 16) then
         if (ms_ncyl .ge. ms_ncylmax) call gen_fail(dk_lineno,
     &        trim(it), 'more than '//trim(fmt_int(ms_ncylmax))//
     &        ' cylinders')
         ms_ncyl = ms_ncyl + 1
         ms_cln(ms_ncyl) = dk_lineno
         call msph_vals('D', 3, 3, trim(it), n)
         do k = 1, 3
            ms_cyl(k, ms_ncyl) = dk_vd(k)
         end do
      else if (kw .eq. 17) then
         call msph_vals('D', 2, 2, trim(it), n)
         ms_off(1) = dk_vd(1)
         ms_off(2) = dk_vd(2)
      else if (kw .eq. 19) then
         call msph_vals('R', 1, 1, trim(it), n)
         ms_eta = dk_vr(1)
         if (.not. (ms_eta .gt. 0. .and. ms_eta .le. 1.))
     &        call gen_fail(dk_lineno, trim(it), 'eta/h = '//
     &        trim(fmt_real(ms_eta))//' must lie in (0, 1]')
      else if (kw .eq. 18) then
         call msph_word(ist2, iend2)
         if (iend2 .ge. ist2 .and.
     &        msph_eq(dk_line(ist2:iend2), 'LEGACY')) then
            ms_iwall = 0
         else if (iend2 .ge. ist2 .and.
     &           msph_eq(dk_line(ist2:iend2), 'ADAMI')) then
            ms_iwall = 1
         else if (iend2 .ge. ist2 .and.
     &           msph_eq(dk_line(ist2:iend2), 'MORRIS')) then
            ms_iwall = 2
         else
            lw = iend2 - ist2 + 1
            if (lw .gt. 40) lw = 40
            if (lw .lt. 0) lw = 0
            call gen_fail(dk_lineno, trim(it), ''''//
     &           dk_line(ist2:ist2+lw-1)//''' is not legacy, adami '//
     &           'or morris')
         endif
      else
         if (ms_nreg .ge. ms_nregmax) call gen_fail(dk_lineno,
     &        trim(it), 'more than '//trim(fmt_int(ms_nregmax))//
     &        ' regions (the solver''s limit)')
         ms_nreg = ms_nreg + 1
         ms_rln(ms_nreg) = dk_lineno
         call msph_vals('I', 1, 1, trim(it), n)
         ms_rph(ms_nreg) = dk_vi(1)
         if (ms_rph(ms_nreg) .lt. 1) call gen_fail(dk_lineno,
     &        trim(it), 'phase '//trim(fmt_int(ms_rph(ms_nreg)))//
     &        ' must be >= 1 (a fluid phase)')
         call msph_word(ist2, iend2)
         if (iend2 .lt. ist2) call gen_fail(dk_lineno, trim(it),
     &        'the kind (rect or circle) is missing after the phase')
         if (msph_eq(dk_line(ist2:iend2), 'RECT')) then
            ms_rkind(ms_nreg) = 1
            call msph_vals('R', 4, 4, trim(it), n)
            do k = 1, 4
               ms_rval(k, ms_nreg) = dk_vr(k)
            end do
            if (.not. (dk_vr(1) .lt. dk_vr(2)))
     &           call gen_fail(dk_lineno, trim(it), 'XMIN = '//
     &           trim(fmt_real(dk_vr(1)))//' must be < XMAX = '//
     &           trim(fmt_real(dk_vr(2))))
            if (.not. (dk_vr(3) .lt. dk_vr(4)))
     &           call gen_fail(dk_lineno, trim(it), 'ZMIN = '//
     &           trim(fmt_real(dk_vr(3)))//' must be < ZMAX = '//
     &           trim(fmt_real(dk_vr(4))))
         else if (msph_eq(dk_line(ist2:iend2), 'CIRCLE')) then
            ms_rkind(ms_nreg) = 2
            call msph_vals('R', 3, 3, trim(it), n)
            do k = 1, 3
               ms_rval(k, ms_nreg) = dk_vr(k)
            end do
            ms_rval(4, ms_nreg) = 0.
            if (.not. (dk_vr(3) .gt. 0.))
     &           call gen_fail(dk_lineno, trim(it), 'R = '//
     &           trim(fmt_real(dk_vr(3)))//' must be > 0')
         else
            lw = iend2 - ist2 + 1
            if (lw .gt. 40) lw = 40
            call gen_fail(dk_lineno, trim(it), 'kind '''//
     &           dk_line(ist2:ist2+lw-1)//''' is not rect or circle')
         endif
      endif
      goto 20

c --- END MICRO-SPH: the checks that need the number of phases N
 30   continue
      if (ms_icol .gt. ms_nph) call gen_fail(ms_ln(2),
     &     'coloured_phase', 'P = '//trim(fmt_int(ms_icol))//
     &     ' is larger than the number of phases N = '//
     &     trim(fmt_int(ms_nph)))
      if (ms_nvis .gt. 1 .and. ms_nvis .ne. ms_nph)
     &     call gen_fail(ms_ln(8), 'viscosity', trim(fmt_int(ms_nvis))
     &     //' values for N = '//trim(fmt_int(ms_nph))//' phases: '//
     &     'give 1 value (every phase) or N values (one per phase)')
      if (ms_nbeta .gt. 1 .and. ms_nbeta .ne. ms_nph)
     &     call gen_fail(ms_ln(6), 'beta', trim(fmt_int(ms_nbeta))//
     &     ' values for N = '//trim(fmt_int(ms_nph))//' phases: '//
     &     'give 1 value (the coloured phase) or N values (one per '//
     &     'phase)')
      if (ms_nrho .gt. 1 .and. ms_nrho .ne. ms_nph)
     &     call gen_fail(ms_ln(9), 'rho0', trim(fmt_int(ms_nrho))//
     &     ' values for N = '//trim(fmt_int(ms_nph))//' phases: '//
     &     'give 1 value or N equal values')
      do k = 2, ms_nrho
         if (ms_rho(k) .ne. ms_rho(1)) call gen_fail(ms_ln(9), 'rho0',
     &        'value '//trim(fmt_int(k))//' = '//
     &        trim(fmt_real(ms_rho(k)))//' differs from value 1 = '//
     &        trim(fmt_real(ms_rho(1)))//': all phases must share '//
     &        'rho0 (unequal densities are not supported)')
      end do
      do k = 1, ms_nreg
         if (ms_rph(k) .gt. ms_nph) call gen_fail(ms_rln(k), 'region',
     &        'phase '//trim(fmt_int(ms_rph(k)))//' is larger than '//
     &        'the number of phases N = '//trim(fmt_int(ms_nph)))
      end do

c     the block's rho0 everywhere, and its gravity for the hydrostatic
c     initialisation
      if (ms_nrho .gt. 0) rho0 = ms_rho(1)
      g_hyd = -ms_grav(2)
      v = rho0
      write(6,*) ' Micro-SPH block, lines ', ms_ln_open, ' to ',
     &     dk_lineno, ': phases ', ms_nph, ', regions ', ms_nreg
      write(6,*) ' rho0 = ', v, ', gravity of the hydrostatic '//
     &     'initialisation = ', g_hyd
      end
