c     check_indat_2D -- validates the INDAT values read by getdata_2D:
c     legacy limits (np < 100000, nb < 12000), values the solver cannot
c     use, and options outside legacy_f's scope (see docs/decks.md).
c     Each failure names the INDAT line and item (error_2D).
      subroutine check_indat_2D
      include 'common.2D'
      double precision dnsnap, dnstep
      character*20 cval
      character*200 cmsg
      character*24 ccount

      if (i_kernel .ne. 1 .and. i_kernel .ne. 2 .and.
     &    i_kernel .ne. 3 .and. i_kernel .ne. 5)
     &     call indat_bad_2D(1, 'i_kernel', i_kernel,
     &     'kernel must be 1, 2, 3 or 5')
      if (i_algorithm .eq. 4) call indat_bad_2D(2, 'i_algorithm', 4,
     &     'Beeman is not supported (the legacy Beeman has dt = 0)')
      if (i_algorithm .lt. 1 .or. i_algorithm .gt. 3)
     &     call indat_bad_2D(2, 'i_algorithm', i_algorithm,
     &     'time stepping must be 1, 2 or 3')
      if (i_densityFilter .lt. 0 .or. i_densityFilter .gt. 2)
     &     call indat_bad_2D(3, 'i_densityFilter', i_densityFilter,
     &     'density filter must be 0, 1 or 2')
      if (i_viscos .lt. 1 .or. i_viscos .gt. 3)
     &     call indat_bad_2D(4, 'i_viscos', i_viscos,
     &     'viscosity must be 1, 2 or 3')
      if (IBC .ne. 1 .and. IBC .ne. 2)
     &     call indat_bad_2D(5, 'IBC', IBC,
     &     'boundary condition must be 1 or 2')
      if (i_periodicOBs(1) .ne. 0 .and. i_periodicOBs(1) .ne. 1)
     &     call indat_bad_2D(6, 'i_periodicOBs(1)', i_periodicOBs(1),
     &     'periodicity flag must be 0 or 1')
      if (i_EoS .ne. 1) call indat_bad_2D(10, 'i_EoS', i_EoS,
     &     'only the Tait EoS (1) is supported (2 and 3 are broken'//
     &     ' in the legacy code)')
      if (.not. (gamma .ge. 1. .and. gamma .le. 20.))
     &     call indat_bad_real_2D(13, 'gamma', gamma,
     &     'must lie in [1, 20]')
      if (.not. (rho0 .gt. 0.)) call indat_bad_real_2D(16, 'rho0',
     &     rho0, 'must be positive')
      if (.not. (B .gt. 0.)) call indat_bad_real_2D(12, 'B', B,
     &     'must be positive')
      if (IBC .eq. 1 .and. .not. (coef .gt. 0.))
     &     call indat_bad_real_2D(14, 'coef', coef,
     &     'must be positive with repulsive boundaries')
      if (IBC .eq. 1 .and. .not. (h_SWL .ne. 0.))
     &     call indat_bad_real_2D(11, 'h_SWL', h_SWL,
     &     'must not be 0 with repulsive boundaries')
      if (.not. (dx .gt. 0.)) call indat_bad_real_2D(22, 'dx', dx,
     &     'must be positive')
      if (.not. (dz .gt. 0.)) call indat_bad_real_2D(24, 'dz', dz,
     &     'must be positive')
      if (.not. (h .gt. 0.)) call indat_bad_real_2D(25, 'h', h,
     &     'must be positive')
      if (np .ge. npar) call indat_bad_2D(26, 'np', np,
     &     'over the legacy limit np < 100000 (use msph)')
      if (nb .ge. nb_max) call indat_bad_2D(27, 'nb', nb,
     &     'over the legacy limit nb < 12000 (use msph)')
      if (nb .lt. 0 .or. nb .gt. np) call indat_bad_2D(27, 'nb', nb,
     &     'must lie in 0..np')
      if (np .lt. 1) call indat_bad_2D(26, 'np', np,
     &     'must be at least 1')
      if (nbf .lt. 0 .or. nbf .gt. nb) call indat_bad_2D(28, 'nbf',
     &     nbf, 'must lie in 0..nb')
      if (.not. (dt .gt. 0.)) call indat_bad_real_2D(30, 'dt', dt,
     &     'must be positive')
      if (.not. (out .gt. 0.)) call indat_bad_real_2D(32, 'out', out,
     &     'must be positive')
c     the PART snapshots the run asks for, against the 4-digit names:
c     at most one per step, so with a fixed time step the smaller of the
c     output times and the steps; with a variable one a warning, and
c     poute_2D stops at snapshot 10000
      dnsnap = (dble(tmax) - dble(trec_ini))/dble(out)
      dnstep = dble(tmax)/dble(dt)
      if (ivar_dt .ne. 1 .and. dnstep .lt. dnsnap) dnsnap = dnstep
      if (dnsnap .ge. 10000.d0) then
         ccount = 'over 1000000000'
         if (dnsnap .lt. 1.d9) write(ccount, '(i0)') int(dnsnap)
         if (ivar_dt .eq. 1) then
            write(cval, '(g14.7)') out
            write(6, 101) trim(adjustl(cval)), tmax, trim(ccount)
         else
            write(cmsg, 100) tmax, trim(ccount)
            call indat_bad_real_2D(32, 'out', out, trim(cmsg))
         endif
      endif
  100 format('tmax = ', g14.7, ' s (line 31) and the fixed time step',
     &     ' ask for ', a, ' snapshots, more than the 9999 that the',
     &     ' 4-digit names PART_nnnn hold: raise the output interval',
     &     ' or lower tmax')
  101 format('warning: INDAT line 32: out = ', a, ' s: tmax = ', g14.7,
     &     ' s (line 31) asks for up to ', a, ' snapshots; the 4-digit',
     &     ' names PART_nnnn stop at 9999, and the run stops there if',
     &     ' the time step lets it get so far')
      if (i_restartRun .lt. 0 .or. i_restartRun .gt. 3)
     &     call indat_bad_2D(37, 'i_restartRun', i_restartRun,
     &     'start option must be 0, 1, 2 or 3')
      if (ivar_dt .eq. 1 .and. .not. (CFL_number .gt. 0.))
     &     call indat_bad_real_2D(38, 'CFL_number', CFL_number,
     &     'must be positive with a variable time step')
      if (i_kernelcorrection .lt. 0 .or. i_kernelcorrection .gt. 2)
     &     call indat_bad_2D(40, 'i_kernelcorrection',
     &     i_kernelcorrection, 'must be 0, 1 (KC) or 2 (KGC)')
      call check_riemann_2D
      if (i_algorithm .eq. 2 .and. ndt_VerletPerform .lt. 1)
     &     call indat_bad_2D(45, 'ndt_VerletPerform',
     &     ndt_VerletPerform, 'must be at least 1 with Verlet')
      if (i_densityFilter .gt. 0 .and. ndt_FilterPerform .lt. 1)
     &     call indat_bad_2D(46, 'ndt_FilterPerform',
     &     ndt_FilterPerform, 'must be at least 1 with a filter')
      if (IBC .eq. 2 .and. ndt_DBCPerform .lt. 1)
     &     call indat_bad_2D(47, 'ndt_DBCPerform', ndt_DBCPerform,
     &     'must be at least 1 with dynamic boundaries')
c     KGC with dynamic boundaries: a legacy behaviour kept, with a note
c     (riemann-and-corrections.md 3.3, 11 item 13)
      if (i_kernelcorrection .eq. 2 .and. IBC .ne. 1) write(6, '(a)')
     &     'note: KGC with dynamic boundaries: boundary particles'//
     &     ' keep the uncorrected kernel gradient, so the pair terms'//
     &     ' are not antisymmetric (riemann-and-corrections.md 3.3,'//
     &     ' 11 item 13)'
      if (i_vort .eq. 1) write(6, '(a)')
     &     'note: vorticity output: the vorticity of DETPART goes to'//
     &     ' MovingBodyHistory.out and of EPART to fort.34, stale'//
     &     ' copies of the last PART step''s'//
     &     ' (riemann-and-corrections.md 10, 11 item 12)'
      end
