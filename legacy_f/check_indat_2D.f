c     check_indat_2D -- validates the INDAT values read by getdata_2D:
c     legacy limits (np < 100000, nb < 12000), values the solver cannot
c     use, and options outside legacy_f's scope (see docs/decks.md).
c     Each failure names the INDAT line and item (error_2D).
      subroutine check_indat_2D
      include 'common.2D'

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
      if (i_restartRun .lt. 0 .or. i_restartRun .gt. 3)
     &     call indat_bad_2D(37, 'i_restartRun', i_restartRun,
     &     'start option must be 0, 1, 2 or 3')
      if (ivar_dt .eq. 1 .and. .not. (CFL_number .gt. 0.))
     &     call indat_bad_real_2D(38, 'CFL_number', CFL_number,
     &     'must be positive with a variable time step')
      if (i_kernelcorrection .ne. 0)
     &     call indat_bad_2D(40, 'i_kernelcorrection',
     &     i_kernelcorrection, 'kernel corrections are not supported')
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
      end
