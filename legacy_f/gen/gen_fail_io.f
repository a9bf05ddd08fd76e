      subroutine gen_fail_io(fname, what)
c     ------------------------------------------------------------------
c     Stops the generator on an error while writing an output file.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) fname, what

      write(0,'(A)') 'SPHYSICSgen_2D: cannot write file '//fname//
     &     ': '//what
      call exit(2)
      end
