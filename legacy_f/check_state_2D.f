c     check_state_2D -- the numerical watchdog, after each step and
c     before its snapshot (issue 17; docs/robustness.md "Watchdog"):
c     every particle's density finite and positive, its pressure,
c     position and velocity finite; the next time step finite and at
c     least 1e-6 of the run's first one (dt_floor, set by SPHYSICS_2D);
c     the time advanced.  Otherwise the run stops naming the step, the
c     time, the particle and the quantity, before a snapshot or RESTART
c     of the bad state is written.  It only reads the state.
c     Twin of src_c/check_state_2d.c.
      subroutine check_state_2D(time_before)
      include 'common.2D'
      real time_before
      integer i
      character*8 qty
      character*8 kind
      character*40 clast
      double precision v

      do i = 1, np
         qty = ' '
         if (.not. (rhop(i) .gt. 0.) .or.
     &       .not. (rhop(i) .le. huge(rhop(i)))) then
            qty = 'density'
            v = rhop(i)
         else if (.not. (abs(p(i)) .le. huge(p(i)))) then
            qty = 'pressure'
            v = p(i)
         else if (.not. (abs(xp(i)) .le. huge(xp(i))) .or.
     &            .not. (abs(zp(i)) .le. huge(zp(i)))) then
            qty = 'position'
            v = zp(i)
            if (.not. (abs(xp(i)) .le. huge(xp(i)))) v = xp(i)
         else if (.not. (abs(up(i)) .le. huge(up(i))) .or.
     &            .not. (abs(wp(i)) .le. huge(wp(i)))) then
            qty = 'velocity'
            v = wp(i)
            if (.not. (abs(up(i)) .le. huge(up(i)))) v = up(i)
         endif
         if (qty .ne. ' ') then
            kind = 'fluid'
            if (i .le. nb) kind = 'boundary'
            call check_state_last_2D(clast)
            write(0, 100) itime, time, i, trim(kind), trim(qty), v,
     &           trim(clast)
            call exit(1)
         endif
      enddo
      if (.not. (dt .ge. dt_floor) .or.
     &    .not. (dt .le. huge(dt))) then
         call check_state_last_2D(clast)
         write(0, 101) itime, time, dt, dt_floor/1.e-6, trim(clast)
         call exit(1)
      endif
      if (.not. (time .gt. time_before)) then
         call check_state_last_2D(clast)
         write(0, 102) itime, time, dt, trim(clast)
         call exit(1)
      endif
  100 format(' SPHYSICS_2D: step ', i0, ', time ', es15.8,
     &     ' s: particle ', i0, ' (', a, '): ', a, ' ', es12.4,
     &     ': the run stops (', a, ')')
  101 format(' SPHYSICS_2D: step ', i0, ', time ', es15.8,
     &     ' s: the time step ', es12.4, ' s is below 1e-6 of the',
     &     ' first one (', es12.4, ' s) or not finite: the run stops (',
     &     a, ')')
  102 format(' SPHYSICS_2D: step ', i0, ', time ', es15.8,
     &     ' s: the time did not advance (the time step ', es12.4,
     &     ' s is below the rounding of the time): the run stops (',
     &     a, ')')
      end

c     check_state_last_2D -- what the stopped run keeps
      subroutine check_state_last_2D(clast)
      include 'common.2D'
      character*(*) clast

      if (ngrab .ge. 1) then
         write(clast, '(a,i4.4,a)') 'PART_', ngrab,
     &        ' and RESTART are kept'
      else
         clast = 'no snapshot yet'
      endif
      end
