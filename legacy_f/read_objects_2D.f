c     read_objects_2D -- reads the moving-object files gate, wavemaker
c     (and a prescribed paddle's motion file), Tsunami_Landslide.txt
c     and Floating_Bodies.txt (all four must exist).  Only the first
c     gate and the first wavemaker are described (anything after the
c     first gate block is ignored).  A wedge flag of 1 reads the wedge
c     (read_wedge_2D), a floating-body flag of 1 the bodies
c     (read_bodies_2D); x_ini, z_ini keep the IPART positions.  A
c     multi-frequency piston whose first start time is not negative is
c     refused (the legacy gives NaN paddle positions).  Prints a note:
c     line for the legacy behaviours that it reproduces.
c     Spec moving-boundaries.md 2, 3, 9; floating-bodies.md 1, 9;
c     file-formats.md 2.4-2.7.
      subroutine read_objects_2D
      include 'common.2D'
      character*24 files(4)
      character*256 line
      character*40 fname
      integer k, nl, iflg, ios, n, i, nmove, nfar
      real phase, dummy, tr, xr, ur, xl, zs
      data files /'gate', 'wavemaker', 'Tsunami_Landslide.txt',
     &     'Floating_Bodies.txt'/

      do k = 1, 4
         open(15, file = files(k), status = 'old', iostat = ios)
         if (ios .ne. 0) call error_2D(files(k), 0, files(k),
     &        'cannot open the file (written by SPHYSICSgen_2D)')
         nl = 0
         call read_int_2D(15, files(k), nl, 'object flag', iflg)
         if (k .eq. 1) then
c     ---- gate (2) ----
            iopt_gate = iflg
            ngate_ini = 1
            ngate_end = 0
            if (iflg .eq. 1) then
               call read_int_2D(15, 'gate', nl, 'first gate particle',
     &              ngate_ini)
               call read_int_2D(15, 'gate', nl, 'last gate particle',
     &              ngate_end)
   10          read(15, '(a)', iostat = ios) line
               if (ios .ne. 0) call error_2D('gate', nl + 1, 'VX VZ',
     &              'missing (the file ends here)')
               nl = nl + 1
               if (len_trim(line) .eq. 0) goto 10
               read(line, *, iostat = ios) VXgate, VZgate
               if (ios .ne. 0) call error_2D('gate', nl, 'VX VZ',
     &              'not two numbers: "'//trim(line)//'"')
               call read_real_2D(15, 'gate', nl, 't_gate', tgate)
               if (ngate_ini .lt. 1 .or. ngate_end .gt. nb .or.
     &             ngate_ini .gt. ngate_end) call error_2D('gate', 3,
     &              'last gate particle', 'the range first..last'//
     &              ' must lie in 1..nb (INDAT line 27)')
               read(15, '(a)', iostat = ios) line
               if (ios .eq. 0) write(6, '(a)') 'note: gate: only the'//
     &              ' first gate moves, the further gate blocks are'//
     &              ' ignored (moving-boundaries.md 9 item 2)'
               if (VZgate .gt. 0.) write(6, '(a)') 'note: gate: its'//
     &              ' z is capped at the initial top zmax_ini, the'//
     &              ' rising gate piles up there'//
     &              ' (moving-boundaries.md 9 item 6)'
            endif
         else if (k .eq. 2) then
c     ---- wavemaker (2) ----
            iopt_wavemaker = iflg
            nwavemaker_ini = 1
            nwavemaker_end = 0
            Nfreq = 0
            kw = 0
            kw1 = 1
            nprescr = 0
            do n = 0, nfreq_max
               A_wavem(n) = 0.
               T_wavem(n) = 0.
               tw_wavem(n) = 0.
            enddo
            if (iflg .eq. 1) then
               call read_int_2D(15, 'wavemaker', nl, 'paddle type',
     &              i_paddleType)
               if (i_paddleType .lt. 1 .or. i_paddleType .gt. 3)
     &              call error_2D('wavemaker', nl, 'paddle type',
     &              'must be 1 (piston), 2 (piston-flap) or 3'//
     &              ' (prescribed motion)')
               call read_int_2D(15, 'wavemaker', nl,
     &              'first paddle particle', nwavemaker_ini)
               call read_int_2D(15, 'wavemaker', nl,
     &              'last paddle particle', nwavemaker_end)
               if (nwavemaker_ini .lt. 1 .or. nwavemaker_end .gt. nb
     &              .or. nwavemaker_ini .gt. nwavemaker_end)
     &              call error_2D('wavemaker', nl,
     &              'last paddle particle', 'the range first..last'//
     &              ' must lie in 1..nb (INDAT line 27)')
               call read_real_2D(15, 'wavemaker', nl, 'X_PaddleCentre',
     &              X_PaddleCentre)
               call read_real_2D(15, 'wavemaker', nl, 'X_start', dummy)
               call read_real_2D(15, 'wavemaker', nl, 'paddle SWL',
     &              paddle_SWL)
               call read_real_2D(15, 'wavemaker', nl, 'flap length',
     &              flap_length)
               call read_real_2D(15, 'wavemaker', nl, 'stroke', stroke)
               call read_real_2D(15, 'wavemaker', nl, 'twavemaker',
     &              dummy)
   20          read(15, '(a)', iostat = ios) line
               if (ios .ne. 0) call error_2D('wavemaker', nl + 1,
     &              'paddle file name', 'missing (the file ends here)')
               nl = nl + 1
               if (len_trim(line) .eq. 0) goto 20
               read(line, *, iostat = ios) fname
               if (ios .ne. 0) call error_2D('wavemaker', nl,
     &              'paddle file name', 'not readable')
               call read_int_2D(15, 'wavemaker', nl, 'Nfreq', Nfreq)
               if (Nfreq .lt. 1 .or. Nfreq .ge. nfreq_max)
     &              call error_2D('wavemaker', nl, 'Nfreq',
     &              'must lie in 1..20')
               do n = 1, Nfreq
                  call read_real_2D(15, 'wavemaker', nl, 'A(n)',
     &                 A_wavem(n))
                  call read_real_2D(15, 'wavemaker', nl, 'T(n)',
     &                 T_wavem(n))
                  call read_real_2D(15, 'wavemaker', nl, 'phase(n)',
     &                 phase)
                  call read_real_2D(15, 'wavemaker', nl, 't_w(n)',
     &                 tw_wavem(n))
                  if (n .eq. 1 .and. i_paddleType .eq. 1 .and.
     &                Nfreq .gt. 1 .and. tw_wavem(1) .ge. 0.)
     &                 call error_2D('wavemaker', nl, 't_w(1)',
     &                 'a piston with several frequencies needs'//
     &                 ' t_w(1) < 0: the legacy divides by T(0) = 0'//
     &                 ' and gives NaN paddle positions at step 1'//
     &                 ' (moving-boundaries.md 6.3, 9 item 1)')
               enddo
               A_wavem(Nfreq + 1) = A_wavem(Nfreq)
               T_wavem(Nfreq + 1) = T_wavem(Nfreq)
               tw_wavem(Nfreq + 1) = 100.*tmax
               if (i_paddleType .eq. 3) then
c     ---- the prescribed motion (2) ----
                  open(16, file = fname, status = 'old', iostat = ios)
                  if (ios .ne. 0) call error_2D(fname, 0, fname,
     &                 'cannot open the prescribed paddle motion'//
     &                 ' (named in wavemaker line 11)')
   30             read(16, *, iostat = ios) tr, xr, ur
                  if (ios .gt. 0) call error_2D(fname, nprescr + 1,
     &                 't x u', 'not three numbers')
                  if (ios .eq. 0) then
                     if (nprescr .ge. nprescr_max) call error_2D(fname,
     &                    nprescr + 1, 't x u', 'Too many timesteps'//
     &                    ' in prescribed paddle motion')
                     nprescr = nprescr + 1
                     t_prescr(nprescr) = tr
                     x_prescr(nprescr) = xr
                     u_prescr(nprescr) = ur
                     goto 30
                  endif
                  close(16)
                  do n = 1, min(10, nprescr)
                     write(6, *) t_prescr(n), x_prescr(n), u_prescr(n)
                  enddo
                  write(6, '(a)') 'note: wavemaker: every paddle'//
     &                 ' particle takes the table''s x, the paddle'//
     &                 ' freezes outside the table''s times'//
     &                 ' (moving-boundaries.md 9 item 5)'
               endif
            endif
         else if (k .eq. 3) then
c     ---- the sliding wedge (floating-bodies.md 9): read_wedge_2D ----
            iopt_RaichlenWedge = iflg
         else
c     ---- floating bodies (floating-bodies.md 1): read_bodies_2D ----
            iopt_FloatingBodies = iflg
         endif
         close(15)
      enddo

      do i = 1, nb
         x_ini(i) = xp(i)
         z_ini(i) = zp(i)
      enddo
      n_wedge = 0
      num_FB = 0
      if (iopt_RaichlenWedge .eq. 1) call read_wedge_2D
      if (iopt_FloatingBodies .eq. 1) then
         call read_bodies_2D
      else
         iopt_FloatingBodies = 0
      endif
c     moving-boundary particles that neither the gate nor the paddle
c     moves (a second gate or wavemaker; the wedge moves them all,
c     the bodies their own)
      nmove = 0
      n = nb
      if (num_FB .gt. 0) n = nbfm
      if (iopt_RaichlenWedge .eq. 1) n = nbf
      do i = nbf + 1, n
         if ((i .lt. ngate_ini .or. i .gt. ngate_end) .and.
     &       (i .lt. nwavemaker_ini .or. i .gt. nwavemaker_end))
     &        nmove = nmove + 1
      enddo
      if ((iopt_gate .eq. 1 .or. iopt_wavemaker .eq. 1) .and.
     &    nmove .gt. 0) write(6, '(a, i0, a)') 'note: ', nmove,
     &     ' moving-boundary particles never move (only the first'//
     &     ' gate and the first wavemaker do: moving-boundaries.md'//
     &     ' 9 item 2)'
c     paddle particles away from the paddle line (the generator's stale
c     companion of the first Dalrymple row)
      nfar = 0
      if (iopt_wavemaker .eq. 1) then
         do i = nwavemaker_ini, nwavemaker_end
            xl = X_PaddleCentre
            if (i_paddleType .eq. 2) then
               zs = zp(i)
               xl = X_PaddleCentre + (0.5*(1. + (zs - paddle_SWL)
     &              /(paddle_SWL + flap_length)))*stroke
            else if (i_paddleType .eq. 3) then
               xl = x_prescr(1)
            endif
            if (abs(x_ini(i) - xl) .gt. dx) nfar = nfar + 1
         enddo
      endif
      if (nfar .gt. 0) write(6, '(a, i0, a)') 'note: wavemaker: ',
     &     nfar, ' paddle particles lie more than dx from the paddle'//
     &     ' line and move with it (the generator''s stale'//
     &     ' companion: moving-boundaries.md 9 item 4)'
      end
