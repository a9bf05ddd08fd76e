c     SPHYSICS_2D -- the solver's main time loop (the legacy main
c     program, here a subroutine so that the launcher SPHYSICS_2D_main
c     can run the single- or double-precision XZ build of it).
c     Spec algorithm.md 14, file-formats.md 3 and 4.
      subroutine SPHYSICS_2D
      include 'common.2D'
      integer iu
      real dt_used, time_before

      iu = 21
      call getdata_2D
      nlost = 0
      E_acc = 0.
      D_acc = 0.
      visc_dt = 0.

c     ENERGY is always created anew; DT is appended to on a restart.
c     (energy_2D and poute_2D append their records themselves.)
      open(iu, file = 'ENERGY', status = 'replace')
      close(iu)
      call energy_2D

      call ini_divide_2D(1)
      call divide_2D(1, nbf, 1)
      call keep_list_2D(1)

      if (i_restartRun .eq. 1 .or. i_restartRun .eq. 3) then
         open(iu, file = 'DT', status = 'unknown', position = 'append')
      else
         open(iu, file = 'DT', status = 'replace')
         write(iu, *) 'time dt1 dt2 dt_new'
      endif
      close(iu)
      open(iu, file = 'MovingBodyHistory.out', status = 'replace')
      close(iu)

      write(6, *) 'In step:   time = ', time, ' itime = ', itime
      dt_floor = 1.e-6*dt
      do while (time .lt. tmax)
         visc_dt = 0.
         if ((time - trec_ini) - out*ngrab .ge. out) then
            iSnapshot = 1
         else
            iSnapshot = 0
         endif

         if (iRiemannSolver .eq. 1 .and. i_algorithm .eq. 1) then
            call step_predictor_corrector_Conservative_2D
         else if (iRiemannSolver .eq. 1) then
            call step_symplectic_Conservative_2D
         else if (i_algorithm .eq. 1) then
            call step_predictor_corrector_2D
         else if (i_algorithm .eq. 2) then
            call step_verlet_2D
         else
            call step_symplectic_2D
         endif
         dt_used = dt
         time_before = time
         itime = itime + 1
         time = time + dt_used
         call check_state_2D(time_before)

         if (iSnapshot .eq. 1) then
            ngrab = ngrab + 1
            call poute_2D(1)
            open(26, file = 'RESTART', status = 'replace')
            write(26, '(i8,e16.8,i8,e16.8)') itime, time, ngrab, dt
            close(26)
         endif

         if (i_densityFilter .gt. 0 .and.
     &       mod(itime, ndt_FilterPerform) .eq. 0) then
            if (ndump .gt. 0) call dump_state_2D(1)
            if (i_densityFilter .eq. 1) then
               call densityFilter_Shepard_2D
            else
               call densityFilter_MLS_2D
            endif
            if (ndump .gt. 0) call dump_state_2D(2)
         else
            if (ndump .gt. 0) call dump_state_2D(0)
         endif

         if (E_acc .gt. out .or. time .eq. trec_ini) then
            call energy_2D
            E_acc = 0.
         else
            E_acc = E_acc + dt
         endif

         D_acc = D_acc + dt
         if (time .ge. t_sta_det .and. time .le. t_end_det .and.
     &       D_acc .ge. dtrec_det) then
            ngrabdet = ngrabdet + 1
            call poute_2D(2)
            D_acc = 0.
         endif
      enddo

      call poute_2D(3)
      write(6, *) 'End: ', itime, ' steps, time = ', time
      end
