      subroutine gen_fail(iline, item, what)
c     ------------------------------------------------------------------
c     Stops the generator on a bad or unsupported deck answer.
c     Message (stderr):
c       SPHYSICSgen_2D: <stdin> line N: <item>: <what is wrong>
c     Exit status 1.  Called before any output file is opened, so
c     nothing is written and no file of the run folder is touched.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iline
      character*(*) item, what

      write(0,'(A)') 'SPHYSICSgen_2D: <stdin> line '//
     &     trim(fmt_int(iline))//': '//item//': '//what
      write(6,'(A)') ' '
      write(6,'(A)') ' SPHYSICSgen_2D stopped (see the message on '//
     &     'stderr); no file has been written.'
      call exit(1)
      end
