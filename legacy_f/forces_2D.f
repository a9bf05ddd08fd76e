c     forces_2D -- the "force evaluation" of the step routines:
c     check_limits, cell lists, pair loop and body force.  Spec
c     algorithm.md 9 (common notation), 17.12 step 1.
      subroutine forces_2D
      include 'common.2D'

      call check_limits_2D
      call rebuild_cells_2D
      call ac_2D
      call correct_2D
      end
