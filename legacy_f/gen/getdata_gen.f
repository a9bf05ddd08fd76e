      subroutine getdata_gen
c     ------------------------------------------------------------------
c     Reads the deck question by question (spec deck-format.md 2),
c     validates every answer, and calls box_2D for the BOX geometry
c     block (which generates the particles).  Answers outside the
c     Micro-SPH legacy_f scope stop the generator (docs/decks.md).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer ln

c --- the optional Micro-SPH block before the legacy answers
      call msph_block

c --- Q1 start option
      it = 'start option'
      write(6,'(A)') ' Start option: 0 = new run, 1 = restart, '//
     &     '2 = new run with check-pointing, 3 = restart with '//
     &     'check-pointing'
      call deck_read('I', trim(it))
      i_restartRun = dk_vi(1)
      write(6,*) i_restartRun
      if (i_restartRun .lt. 0 .or. i_restartRun .gt. 3)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_restartRun))//' is not one of 0, 1, 2, 3')

c --- Q2 kernel
      it = 'kernel'
      write(6,'(A)') ' Kernel: 1 = Gaussian, 2 = quadratic, '//
     &     '3 = cubic spline, 5 = Wendland quintic'
      call deck_read('I', trim(it))
      i_kernel = dk_vi(1)
      write(6,*) i_kernel
      if (i_kernel .lt. 1 .or. i_kernel .gt. 5 .or. i_kernel .eq. 4)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_kernel))//' is not one of 1, 2, 3, 5 '//
     &     '(the legacy has no such kernel)')

c --- Q3 time stepping, Q3a Verlet period
      it = 'time-stepping scheme'
      write(6,'(A)') ' Time stepping: 1 = predictor-corrector, '//
     &     '2 = Verlet, 3 = symplectic, 4 = Beeman'
      call deck_read('I', trim(it))
      i_algorithm = dk_vi(1)
      ln_alg = dk_ln(1)
      write(6,*) i_algorithm
      if (i_algorithm .eq. 4) call gen_fail(dk_ln(1), trim(it),
     &     'answer 4 (Beeman) is not supported: the legacy Beeman '//
     &     'integrator is broken (dt = 0, spec README item 10); '//
     &     'use 1, 2 or 3')
      if (i_algorithm .lt. 1 .or. i_algorithm .gt. 3)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_algorithm))//' is not one of 1, 2, 3 '//
     &     '(the legacy would silently build Beeman)')
      if (i_algorithm .eq. 2) then
         it = 'Verlet period ndt_VerletPerform'
         write(6,'(A)') ' Verlet: full step every N steps, N ?'
         call deck_read('I', trim(it))
         ndt_VerletPerform = dk_vi(1)
         write(6,*) ndt_VerletPerform
         if (ndt_VerletPerform .lt. 1)
     &        call gen_fail(dk_ln(1), trim(it), 'answer '//
     &        trim(fmt_int(ndt_VerletPerform))//' must be >= 1 '//
     &        '(0 divides by zero in the solver)')
      else
         ndt_VerletPerform = 0
      endif

c --- Q4 density filter, Q4a period
      it = 'density filter'
      write(6,'(A)') ' Density filter: 0 = none, 1 = Shepard, 2 = MLS'
      call deck_read('I', trim(it))
      i_densityFilter = dk_vi(1)
      write(6,*) i_densityFilter
      if (i_densityFilter .lt. 0 .or. i_densityFilter .gt. 2)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_densityFilter))//' is not one of 0, 1, 2')
      if (i_densityFilter .gt. 0) then
         it = 'filter period ndt_FilterPerform'
         write(6,'(A)') ' Filter applied every N steps, N ?'
         call deck_read('I', trim(it))
         ndt_FilterPerform = dk_vi(1)
         write(6,*) ndt_FilterPerform
         if (ndt_FilterPerform .lt. 1)
     &        call gen_fail(dk_ln(1), trim(it), 'answer '//
     &        trim(fmt_int(ndt_FilterPerform))//' must be >= 1')
      else
         ndt_FilterPerform = 0
      endif

c --- Q5 kernel correction
      it = 'kernel correction'
      write(6,'(A)') ' Kernel correction: 0 = none, 1 = kernel '//
     &     'correction, 2 = kernel gradient correction'
      call deck_read('I', trim(it))
      i_kernelcorrection = dk_vi(1)
      write(6,*) i_kernelcorrection
      if (i_kernelcorrection .lt. 0 .or. i_kernelcorrection .gt. 2)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_kernelcorrection))//
     &     ' is not one of 0, 1, 2')

c --- Q6 viscosity model, Q7 value
      it = 'viscosity model'
      write(6,'(A)') ' Viscosity: 1 = artificial, 2 = laminar, '//
     &     '3 = laminar + SPS'
      call deck_read('I', trim(it))
      i_viscos = dk_vi(1)
      write(6,*) i_viscos
      if (i_viscos .lt. 1 .or. i_viscos .gt. 3)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_viscos))//' is not one of 1, 2, 3')
      it = 'viscosity value'
      write(6,'(A)') ' Viscosity value (alpha if artificial, '//
     &     'kinematic viscosity otherwise)'
      call deck_read('R', trim(it))
      viscos_val = dk_vr(1)
      write(6,*) viscos_val
      if (viscos_val .lt. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(viscos_val))//' is negative')

c --- Q8 vorticity output
      it = 'vorticity output flag'
      write(6,'(A)') ' Write vorticity files (1 = yes, 0 = no) ?'
      call deck_read('I', trim(it))
      i_vort = dk_vi(1)
      write(6,*) i_vort
      call check_flag(i_vort, dk_ln(1), trim(it))

c --- Q9 equation of state, Q10 depth, Q11 sound-speed coefficient
      it = 'equation of state'
      write(6,'(A)') ' Equation of state: 1 = Tait, 2 = ideal gas, '//
     &     '3 = Morris'
      call deck_read('I', trim(it))
      i_EoS = dk_vi(1)
      write(6,*) i_EoS
      if (i_EoS .eq. 2) call gen_fail(dk_ln(1), trim(it),
     &     'answer 2 (ideal gas) is not supported: the legacy '//
     &     'generator never sets B (non-finite densities, spec '//
     &     'README item 10); use 1 (Tait)')
      if (i_EoS .eq. 3) call gen_fail(dk_ln(1), trim(it),
     &     'answer 3 (Morris) is not supported: the legacy solver '//
     &     'never sets c0 (p = 0, spec README item 10); use 1 (Tait)')
      if (i_EoS .ge. 4) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(i_EoS))//' is not available '//
     &     '(legacy stop); use 1 (Tait)')
      if (i_EoS .ne. 1) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(i_EoS))//' is not one of 1, 2, 3')
      it = 'maximum depth h_SWL'
      write(6,'(A)') ' Maximum depth h_SWL (for B) ?'
      call deck_read('R', trim(it))
      h_SWL = dk_vr(1)
      write(6,*) h_SWL
      if (h_SWL .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(h_SWL))//' must be > 0')
      it = 'speed-of-sound coefficient'
      write(6,'(A)') ' Coefficient of the speed of sound '//
     &     '(10 - 40) ?'
      call deck_read('R', trim(it))
      coef = dk_vr(1)
      write(6,*) coef
      if (coef .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(coef))//' must be > 0')
c     B = coef^2 rho0 g h_SWL / gamma, left to right in single (g =
c     9.81 even with the gravity of a Micro-SPH block), or from the
c     block's c0: B = c0^2 rho0 / gamma
      if (i_msph .eq. 1 .and. ms_ln(10) .gt. 0) then
         B = ms_c0*ms_c0*rho0/gamma
      else
         B = coef*coef*rho0*g*h_SWL/gamma
      endif
      TE0 = 0.
      write(6,*) ' B = ', B, '  c0 = ', sqrt(gamma*B/rho0)

c --- Q12 boundary condition, Q12a / Q12b
      it = 'boundary condition'
      write(6,'(A)') ' Boundary condition: 1 = repulsive force '//
     &     '(Monaghan), 2 = dynamic particles (Dalrymple)'
      call deck_read('I', trim(it))
      IBC = dk_vi(1)
      write(6,*) IBC
      if (IBC .ne. 1 .and. IBC .ne. 2)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(IBC))//' is not one of 1, 2')
      if (IBC .eq. 1) then
         it = 'wall viscosity'
         write(6,'(A)') ' Wall viscosity for the repulsive force ?'
         call deck_read('R', trim(it))
         visc_wall = dk_vr(1)
         write(6,*) visc_wall
         if (visc_wall .lt. 0.) call gen_fail(dk_ln(1), trim(it),
     &        'answer '//trim(fmt_real(visc_wall))//' is negative')
         ndt_DBCPerform = 0
      else
         it = 'DBC update period ndt_DBCPerform'
         write(6,'(A)') ' Boundary density update every N steps, '//
     &        'N ? (1 = every step)'
         call deck_read('I', trim(it))
         ndt_DBCPerform = dk_vi(1)
         ln_dbc = dk_ln(1)
         write(6,*) ndt_DBCPerform
         if (ndt_DBCPerform .lt. 0)
     &        call gen_fail(dk_ln(1), trim(it), 'answer '//
     &        trim(fmt_int(ndt_DBCPerform))//' is negative')
         visc_wall = 0.
c        legacy: 0 becomes 1, then Verlet needs 1
         if (ndt_DBCPerform .eq. 0) ndt_DBCPerform = 1
         if (i_algorithm .eq. 2) then
            if (ndt_DBCPerform .ne. 1) call gen_fail(dk_ln(1),
     &           trim(it), 'answer '//
     &           trim(fmt_int(ndt_DBCPerform))//' is not allowed '//
     &           'with the Verlet scheme (legacy stop: Verlet '//
     &           'needs 0 or 1, deck line '//
     &           trim(fmt_int(ln_alg))//')')
            write(6,'(A)') ' Verlet: boundary densities are '//
     &           'updated every step (ndt_DBCPerform = 1)'
         endif
      endif

c --- Q13 geometry, Q14 lattice
      it = 'geometry'
      write(6,'(A)') ' Geometry: 1 = BOX, 2 = BEACH, '//
     &     '3 = external geometry'
      call deck_read('I', trim(it))
      i_geometry = dk_vi(1)
      write(6,*) i_geometry
      if (i_geometry .eq. 3)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_geometry))//' is not supported by '//
     &     'legacy_f (only 1 = BOX)')
      if (i_geometry .ne. 1 .and. i_geometry .ne. 2)
     &     call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(i_geometry))//
     &     ' is not one of 1, 2, 3 (legacy stop)')
      it = 'fluid lattice'
      write(6,'(A)') ' Fluid lattice: 1 = simple cubic (SC), '//
     &     '2 = body-centred (BCC)'
      call deck_read('I', trim(it))
      lattice = dk_vi(1)
      write(6,*) lattice
c     legacy rule: only 2 adds the BCC points, but every answer other
c     than 1 halves the fluid masses
      if (lattice .ne. 1 .and. lattice .ne. 2)
     &     write(6,'(A)') ' note: lattice '//trim(fmt_int(lattice))//
     &     ' gives SC points with the BCC mass factor 0.5 (legacy rule)'
      if (lattice .eq. 1) then
         vnorm_mass = 1.
      else
         vnorm_mass = 0.5
      endif

c --- BOX or BEACH block: geometry, container, objects, fluid
      if (i_geometry .eq. 2 .and. i_msph .eq. 1) call gen_fail(
     &     ms_ln_open, 'Micro-SPH block', 'the Micro-SPH block needs '//
     &     'the BOX geometry (geometry answer 1), not 2 = BEACH')
      if (i_geometry .eq. 1) then
         call box_2D
      else
         call beach_2D
      endif

c --- Q16 .. Q21 run control
      it = 'tmax, out'
      write(6,'(A)') ' Run length tmax and output interval out ?'
      call deck_read('RR', trim(it))
      tmax = dk_vr(1)
      out = dk_vr(2)
      write(6,*) tmax, out
      if (tmax .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'tmax = '//trim(fmt_real(tmax))//' must be > 0')
      if (out .le. 0.) call gen_fail(dk_ln(2), trim(it),
     &     'out = '//trim(fmt_real(out))//' must be > 0')
      it = 'first output time trec_ini'
      write(6,'(A)') ' Time of the first output ?'
      call deck_read('R', trim(it))
      trec_ini = dk_vr(1)
      write(6,*) trec_ini
      it = 'detailed output dtrec_det, t_sta_det, t_end_det'
      write(6,'(A)') ' Detailed output: interval, start, end ?'
      call deck_read('RRR', trim(it))
      dtrec_det = dk_vr(1)
      t_sta_det = dk_vr(2)
      t_end_det = dk_vr(3)
      write(6,*) dtrec_det, t_sta_det, t_end_det
      if (t_end_det .ge. t_sta_det .and. dtrec_det .le. 0.)
     &     call gen_fail(dk_ln(1), trim(it), 'interval '//
     &     trim(fmt_real(dtrec_det))//' must be > 0 when the '//
     &     'detailed output is enabled (end >= start)')
      it = 'initial dt, variable-dt flag'
      write(6,'(A)') ' Initial time step dt and variable-dt flag '//
     &     '(1 = yes) ?'
      call deck_read('RI', trim(it))
      dt = dk_vr(1)
      ivar_dt = dk_vi(2)
      write(6,*) dt, ivar_dt
      if (dt .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'dt = '//trim(fmt_real(dt))//' must be > 0')
      call check_flag(ivar_dt, dk_ln(2), trim(it))
      it = 'CFL number'
      write(6,'(A)') ' CFL number (0.1 - 0.5) ?'
      call deck_read('R', trim(it))
      CFL_number = dk_vr(1)
      write(6,*) CFL_number
      if (CFL_number .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(CFL_number))//' must be > 0')
      it = 'smoothing-length coefficient'
      write(6,'(A)') ' h = coefficient*sqrt(dx*dx+dz*dz): '//
     &     'coefficient ?'
      call deck_read('R', trim(it))
      coefficient = dk_vr(1)
      ln_coefh = dk_ln(1)
      write(6,*) coefficient
      if (coefficient .le. 0.) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_real(coefficient))//' must be > 0')
c     sum and root in double, times the widened coefficient, one
c     rounding to single
      h = real(coefficient*sqrt(dx*dx+dz*dz), 4)
      write(6,*) ' h = ', h

c --- Q22 Riemann solver
      it = 'Riemann solver'
      write(6,'(A)') ' Riemann solver: 0 = none, 1 = conservative '//
     &     '(Vila), 2 = non-conservative (Parshikov)'
      call deck_read('I', trim(it))
      iRiemannSolver = dk_vi(1)
      write(6,*) iRiemannSolver
      if (iRiemannSolver .lt. 0 .or. iRiemannSolver .gt. 2)
     &     call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(iRiemannSolver))//
     &     ' is not one of 0, 1, 2')
      iTVD = 0
      beta_lim = 0.
      if (iRiemannSolver .gt. 0) then
c ---    the checks after Q22 (deck-format.md 2), made before Q22a
c        here: artificial viscosity stops; the conservative
c        formulation with SPS, Verlet or Beeman stops the legacy
c        makefile writer after INDAT and IPART: refused before any
c        file.  Then Q22a; a density filter is switched off (its
c        period stays in INDAT)
         ln = dk_ln(1)
         if (i_viscos .eq. 1) call gen_fail(ln, 'Riemann solver',
     &        'a Riemann solver with artificial viscosity (answer 1 '//
     &        'of the viscosity question): legacy stop')
         if (iRiemannSolver .eq. 1 .and. i_viscos .eq. 3)
     &        call gen_fail(ln, 'Riemann solver', 'the conservative '//
     &        'formulation with laminar + SPS viscosity: the legacy '//
     &        'makefile writer stops (after INDAT and IPART)')
         if (iRiemannSolver .eq. 1 .and. i_algorithm .ne. 1 .and.
     &        i_algorithm .ne. 3) call gen_fail(ln, 'Riemann solver',
     &        'the conservative formulation with Verlet or Beeman: '//
     &        'the legacy makefile writer stops (after INDAT and '//
     &        'IPART)')
         it = 'TVD flag, limiter beta_lim'
         write(6,'(A)') ' TVD (1 = yes), slope limiter beta_lim ?'
         call deck_read('IR', trim(it))
         iTVD = dk_vi(1)
         beta_lim = dk_vr(2)
         write(6,*) iTVD, beta_lim
         if (i_densityFilter .gt. 0) then
            write(6,'(A)') ' WARNING: the density filter is switched'//
     &           ' off with a Riemann solver'
            i_densityFilter = 0
         endif
      endif

c --- Q23 compiler (only validated), Q24 position precision
      it = 'compiler'
      write(6,'(A)') ' Compiler: 1 = gfortran, 2 = ifort, '//
     &     '3 = win_ifort, 4 = Silverfrost (ignored by Micro-SPH)'
      call deck_read('I', trim(it))
      i_compile_opt = dk_vi(1)
      write(6,*) i_compile_opt
      it = 'position precision'
      write(6,'(A)') ' Precision of the positions: 1 = single, '//
     &     '2 = double'
      call deck_read('I', trim(it))
      i_Precision = dk_vi(1)
      write(6,*) i_Precision
      if (i_Precision .ne. 1 .and. i_Precision .ne. 2)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(i_Precision))//' is not 1 (single) or '//
     &     '2 (double) (legacy stop)')
      end
