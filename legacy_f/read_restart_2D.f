c     read_restart_2D -- start options 1-3: reads RESTART (step,
c     time, PART counter, dt; format I8,E16.8,I8,E16.8).  When the step
c     is positive the run continues from PART_<ngrab> with that time
c     and dt.  Spec file-formats.md 3.5, 4.6.
      subroutine read_restart_2D
      include 'common.2D'
      integer ios, it, ng
      real tr, dtr
      character*128 line

      open(12, file = 'RESTART', status = 'old', iostat = ios)
      if (ios .ne. 0) call error_2D('RESTART', 0, 'RESTART',
     &     'cannot open the file, needed by start option 1, 2 or 3'//
     &     ' (INDAT line 37)')
      read(12, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D('RESTART', 1, 'itime, time,'//
     &     ' ngrab, dt', 'missing (empty file)')
      read(line, '(i8,e16.8,i8,e16.8)', iostat = ios) it, tr, ng, dtr
      if (ios .ne. 0 .or. line(1:48) .eq. ' ')
     &     call error_2D('RESTART', 1, 'itime, time, ngrab, dt',
     &     'not in the layout (I8,E16.8,I8,E16.8): "'//
     &     trim(line)//'"')
      close(12)
      if (it .lt. 0 .or. ng .lt. 0 .or. ng .gt. 9999)
     &     call error_2D('RESTART', 1, 'itime, ngrab',
     &     'must be >= 0 (and ngrab <= 9999)')
      if (it .gt. 0) then
         if (.not. (dtr .gt. 0.)) call error_2D('RESTART', 1, 'dt',
     &        'must be positive')
         itime = it
         ngrab = ng
         time = tr
         dt = dtr
      endif
      end
