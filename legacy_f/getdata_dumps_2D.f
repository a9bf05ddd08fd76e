c     getdata_dumps_2D -- debugging aid: reads the environment variable
c     MSPH_DUMP_STEPS (a list of step numbers, e.g. "1,2,30"); after
c     each of those steps dump_state_2D writes dump_stepNNNN.txt in the
c     layout of ../shared/sphysics-ref/V1_*/dumps (see docs/fidelity.md).
      subroutine getdata_dumps_2D
      include 'common.2D'
      character*256 str
      integer k, ios, n

      ndump = 0
      call get_environment_variable('MSPH_DUMP_STEPS', str, n, ios)
      if (ios .ne. 0 .or. n .eq. 0) return
      do k = 1, 64
         idump_steps(k) = -1
      enddo
      read(str, *, iostat = ios) (idump_steps(k), k = 1, 64)
      do k = 1, 64
         if (idump_steps(k) .ge. 0) ndump = k
      enddo
      end
