c     getdata_2D -- start-up of the solver: reads INDAT, the Micro-SPH
c     options (MICROSPH, when present), the particle file (IPART, or
c     PART_<ngrab> on a restart), NORMALS.init (Monaghan boundaries) and
c     the moving-object files, validates them, and sets the derived
c     constants, the cell grid and the phases.
c     Spec algorithm.md 2, 17.1; file-formats.md 2, 4.6.
      subroutine getdata_2D
      include 'common.2D'
      integer nl, i, iu, iaxis, ifar
      integer*8 ncells
      real xmin_b, xmax_b, zmin_b, spanx, spanz, spanc
      double precision dmean, dfar, dd
      character*20 src

      iu = 11
      open(iu, file = 'INDAT', status = 'old', iostat = i)
      if (i .ne. 0) call error_2D('INDAT', 0, 'INDAT',
     &     'cannot open the file (run SPHYSICSgen_2D here first)')
      nl = 0
      call read_int_2D (iu, 'INDAT', nl, 'i_kernel', i_kernel)
      call read_int_2D (iu, 'INDAT', nl, 'i_algorithm', i_algorithm)
      call read_int_2D (iu, 'INDAT', nl, 'i_densityFilter',
     &     i_densityFilter)
      call read_int_2D (iu, 'INDAT', nl, 'i_viscos', i_viscos)
      call read_int_2D (iu, 'INDAT', nl, 'IBC', IBC)
      call read_int_2D (iu, 'INDAT', nl, 'i_periodicOBs(1)',
     &     i_periodicOBs(1))
      call read_int_2D (iu, 'INDAT', nl, 'i_periodicOBs(2)',
     &     i_periodicOBs(2))
      call read_int_2D (iu, 'INDAT', nl, 'i_periodicOBs(3)',
     &     i_periodicOBs(3))
      call read_int_2D (iu, 'INDAT', nl, 'lattice', lattice)
      call read_int_2D (iu, 'INDAT', nl, 'i_EoS', i_EoS)
      call read_real_2D(iu, 'INDAT', nl, 'h_SWL', h_SWL)
      call read_real_2D(iu, 'INDAT', nl, 'B', B)
      call read_real_2D(iu, 'INDAT', nl, 'gamma', gamma)
      call read_real_2D(iu, 'INDAT', nl, 'coef', coef)
      call read_real_2D(iu, 'INDAT', nl, 'eps', eps)
      call read_real_2D(iu, 'INDAT', nl, 'rho0', rho0)
      call read_real_2D(iu, 'INDAT', nl, 'viscos_val', viscos_val)
      call read_real_2D(iu, 'INDAT', nl, 'visc_wall', visc_wall)
      call read_real_2D(iu, 'INDAT', nl, 'vlx', vlx)
      call read_real_2D(iu, 'INDAT', nl, 'vly', vly)
      call read_real_2D(iu, 'INDAT', nl, 'vlz', vlz)
      call read_real_2D(iu, 'INDAT', nl, 'dx', dx)
      call read_real_2D(iu, 'INDAT', nl, 'dy', dy)
      call read_real_2D(iu, 'INDAT', nl, 'dz', dz)
      call read_real_2D(iu, 'INDAT', nl, 'h', h)
      call read_int_2D (iu, 'INDAT', nl, 'np', np)
      call read_int_2D (iu, 'INDAT', nl, 'nb', nb)
      call read_int_2D (iu, 'INDAT', nl, 'nbf', nbf)
      call read_int_2D (iu, 'INDAT', nl, 'ivar_dt', ivar_dt)
      call read_real_2D(iu, 'INDAT', nl, 'dt', dt)
      call read_real_2D(iu, 'INDAT', nl, 'tmax', tmax)
      call read_real_2D(iu, 'INDAT', nl, 'out', out)
      call read_real_2D(iu, 'INDAT', nl, 'trec_ini', trec_ini)
      call read_real_2D(iu, 'INDAT', nl, 'dtrec_det', dtrec_det)
      call read_real_2D(iu, 'INDAT', nl, 't_sta_det', t_sta_det)
      call read_real_2D(iu, 'INDAT', nl, 't_end_det', t_end_det)
      call read_int_2D (iu, 'INDAT', nl, 'i_restartRun', i_restartRun)
      call read_real_2D(iu, 'INDAT', nl, 'CFL_number', CFL_number)
      call read_real_2D(iu, 'INDAT', nl, 'TE0', TE0)
      call read_int_2D (iu, 'INDAT', nl, 'i_kernelcorrection',
     &     i_kernelcorrection)
      call read_int_2D (iu, 'INDAT', nl, 'iRiemannSolver',
     &     iRiemannSolver)
      call read_int_2D (iu, 'INDAT', nl, 'iTVD', iTVD)
      call read_real_2D(iu, 'INDAT', nl, 'beta_lim', beta_lim)
      call read_int_2D (iu, 'INDAT', nl, 'i_vort', i_vort)
      call read_int_2D (iu, 'INDAT', nl, 'ndt_VerletPerform',
     &     ndt_VerletPerform)
      call read_int_2D (iu, 'INDAT', nl, 'ndt_FilterPerform',
     &     ndt_FilterPerform)
      call read_int_2D (iu, 'INDAT', nl, 'ndt_DBCPerform',
     &     ndt_DBCPerform)
      close(iu)
      call check_indat_2D
      call read_microsph_2D

c     ---- constants needed while reading the particles ----
      cs0 = sqrt(gamma*B/rho0)
      i_gamma = nint(gamma)
      icount_DBC = 0
      icount_Verlet = 0
      if (lattice .eq. 1) then
         vnorm_mass = 1.
      else
         vnorm_mass = 0.5
      endif
      if (IBC .eq. 1) then
         ovbeta  = 1./(coef/10.)
         ovbeta2 = 1./((coef/10.)*(coef/10.))
      else
         ovbeta  = 0.
         ovbeta2 = 0.
      endif

c     ---- restart information and the particle file ----
      itime = 0
      ngrab = 0
      ngrabdet = 0
      time = 0.
      if (i_restartRun .ne. 0) call read_restart_2D
      if (itime .gt. 0) then
         call read_particles_2D(ngrab)
      else
         itime = 0
         ngrab = 0
         call read_particles_2D(0)
      endif

      do i = 1, np
         TEp(i) = 0.
         call EoS_Tait_2D(rhop(i), p(i), cs(i))
         iflag(i) = 1
         pVol(i) = pm(i)/rhop(i)
      enddo
      if (iRiemannSolver .eq. 1) call ini_Conservative_2D
      if (i_algorithm .eq. 2) then
         do i = 1, np
            xo(i)    = xp(i)
            zo(i)    = zp(i)
            uo(i)    = up(i)
            wo(i)    = wp(i)
            rhoo(i)  = rhop(i)
            TEo(i)   = TEp(i)
            um1(i)   = up(i)
            wm1(i)   = wp(i)
            rhom1(i) = rhop(i)
            TEm1(i)  = TEp(i)
         enddo
      endif

      if (IBC .eq. 1) then
         call read_normals_2D
         call updateNormals_2D(1, nb)
         nstart = nb + 1
      else
         nstart = 1
      endif
      nbfm = 0
      call read_objects_2D

c     ---- derived constants, in the legacy order (17.1) ----
      deltap = sqrt(dx*dx + dz*dz)/2.
      Smag = (0.12*deltap)*(0.12*deltap)
      Blin = ((2./3.)*0.0066*deltap)*deltap
      pi = 4.*atan(1.)
      twopi = 2.*pi
      two_h = 2.*h
      four_h = 4.*h
      six_h = 6.*h
      h_100 = 0.01*h
      h_1000 = 0.001*h
      hh = h*h
      fourh2 = 4.*hh
      i_tensile = 0
      if (i_kernel .eq. 1) then
         a1 = 1./pi
         a2 = a1/(h*h)
         aa = a1/(h*h*h)
         adh = a2
         f1 = -2.*aa/1.
         Wdeltap = a2*exp(-0.5/1.)
         od_Wdeltap = 1./Wdeltap
         i_tensile = 1
      else if (i_kernel .eq. 2) then
         a1 = 10./(pi*7.)
         a2 = a1/hh
         aa = a1/(hh*h)
         b1 = 21.*a2/20.
         e1 = 21.*aa/20.
         adh = b1
      else if (i_kernel .eq. 3) then
         a1 = 10./(pi*7.)
         a2 = a1/hh
         aa = a1/(hh*h)
         adh = a2
         a24 = 0.25*a2
         c1 = -3.*aa
         d1 = 9.*aa/4.
         c2 = -(3.*aa/4.)
         Wdeltap = a2*(1. - 1.5*(1./1.5)*(1./1.5)
     &        + 0.75*(1./1.5)*(1./1.5)*(1./1.5))
         od_Wdeltap = 1./Wdeltap
         i_tensile = 1
      else
         Awen = 0.557/hh
         Bwen = -2.7852/(hh*h)
         adh = Awen
      endif
      eta = 0.1*h
c     viscous_eta (docs/microsph.md "Wall treatment")
      if (i_microsph .eq. 1 .and. visc_eta .gt. 0.) eta = visc_eta*h
      eta2 = eta*eta
      if (i_microsph .eq. 0) then
         grx = 0.
         grz = -9.81
      endif

c     ---- domain and cell grid ----
      xmin = xp(1)
      xmax = xp(1)
      zmin = zp(1)
      zmax = zp(1)
      do i = 2, nb
         if (xp(i) .gt. xmax) xmax = xp(i)
         if (xp(i) .lt. xmin) xmin = xp(i)
         if (zp(i) .gt. zmax) zmax = zp(i)
         if (zp(i) .lt. zmin) zmin = zp(i)
      enddo
      xmax_b = xmax
      if (i_periodicOBs(1) .eq. 1) xmax_b = xmax + vnorm_mass*dx
      xmin_b = xmin
      zmin_b = zmin
      xmax_container = xmax_b
      xmin_container = xmin_b
      zmin_container = zmin_b
      xmax_container_double = xmax_container
      xmin_container_double = xmin_container
      do i = nb + 1, np
         if (xp(i) .gt. xmax) xmax = xp(i)
         if (xp(i) .lt. xmin) xmin = xp(i)
         if (zp(i) .gt. zmax) zmax = zp(i)
         if (zp(i) .lt. zmin) zmin = zp(i)
      enddo
      if (i_periodicOBs(1) .ne. 1) xmax = xmax + 0.1*h
      xmin = xmin - 0.1*h
      zmax = zmax + 0.1*h
      zmin = zmin - 0.1*h
      if (iopt_wavemaker .eq. 1 .and. i_paddleType .eq. 2) then
         write(6, *) 'Correcting xmin for paddle'
         if (X_PaddleCentre - 1.5*stroke .lt. xmin)
     &        xmin = X_PaddleCentre - 1.5*stroke
      endif
      zmax_ini = zmax
      xtrash = 2.*xmax
      ztrash = 0.
      one_over_h = 1./h
      one_over_2h = 1./(2.*h)
c     the spans in cells of side 2h in single precision first: a span
c     that is not finite or reaches 2**24 is refused before it becomes an
c     integer (src_c/cell_grid.h), naming the particle farthest from the
c     others; the cell count is formed in 64 bits
      spanx = (xmax - xmin)*one_over_2h
      spanz = (zmax - zmin)*one_over_2h
      spanc = (xmax_container - xmin)*one_over_2h
      if (i_periodicOBs(1) .ne. 1) spanc = 0.
      if (.not. (spanx .ge. 0. .and. spanx .lt. 16777216.) .or.
     &    .not. (spanz .ge. 0. .and. spanz .lt. 16777216.) .or.
     &    .not. (spanc .ge. 0. .and. spanc .lt. 16777216.)) then
         iaxis = 0
         if (spanz .gt. spanx .or. spanz .ne. spanz) iaxis = 1
         dmean = 0.d0
         do i = 1, np
            if (iaxis .eq. 0) dmean = dmean + dble(xp(i))/dble(np)
            if (iaxis .eq. 1) dmean = dmean + dble(zp(i))/dble(np)
         enddo
         dfar = -1.d0
         ifar = 1
         do i = 1, np
            if (iaxis .eq. 0) dd = abs(dble(xp(i)) - dmean)
            if (iaxis .eq. 1) dd = abs(dble(zp(i)) - dmean)
            if (.not. (dd .le. dfar)) then
               dfar = dd
               ifar = i
            endif
         enddo
         src = 'IPART'
         if (mod(i_restartRun, 2) .eq. 1) src = 'the restart snapshot'
         write(0, 101) spanx, spanz, 2.*h, ifar, trim(src), ifar,
     &        xp(ifar), zp(ifar)
         call exit(1)
      endif
      ncx = int(spanx) + 1
      ncz = int(spanz) + 1
      zcontrol = zmin + real(2*ncz)*h
      if (i_periodicOBs(1) .eq. 1)
     &     ncx = min(ncx, int(spanc))
      ncells = int(ncx, 8)*int(ncz, 8)
      if (ncells .gt. int(nct_max, 8) .or. ncx .lt. 1) then
         nct = int(min(ncells, int(huge(nct), 8)))
         write(0, 100) ncx, ncz, nct, nct_max
         call exit(1)
      endif
      nct = int(ncells)
      ncz_ini = ncz
      nct_ini = nct
  100 format(' SPHYSICS_2D: the cell grid of ', i8, ' x ', i8, ' = ',
     &     i10, ' cells of side 2h exceeds the legacy limit of ', i6,
     &     ' cells (or is empty)')
  101 format(' SPHYSICS_2D: the particles span ', es12.4, ' x ',
     &     es12.4, ' cells of side 2h = ', es12.4, ' m, beyond',
     &     ' 16777216 per direction: particle ', i8, ' (', a,
     &     ' line ', i8, ') at (', es12.4, ', ', es12.4,
     &     ') lies far from the others')

      if (i_microsph .eq. 1) call color_index
      if (i_microsph .eq. 1) call check_dt_microsph_2D
      call getdata_dumps_2D
      write(6, *) 'np, nb, nbf = ', np, nb, nbf
      write(6, *) 'h = ', h, ' dt = ', dt
      write(6, *) 'cell grid ncx, ncz, nct = ', ncx, ncz, nct
      end
