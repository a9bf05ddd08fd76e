      subroutine open_out(iunit, fname)
c     ------------------------------------------------------------------
c     Opens (creates or replaces) an output file of the run folder.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iunit, ios
      character*(*) fname

      open(iunit, file=fname, status='replace', form='formatted',
     &     iostat=ios)
      if (ios .ne. 0) call gen_fail_io(fname, 'open failed')
      end
