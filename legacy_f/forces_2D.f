c     forces_2D -- the "force evaluation" of the step routines:
c     check_limits, cell lists, pair loop and body force; with Micro-SPH
c     options the colour, normal and curvature passes before the pair
c     loop and the surface-tension and adhesion accelerations after it,
c     in the order of spec microsph.md 4.  Spec algorithm.md 9 (common
c     notation), 17.12 step 1.
      subroutine forces_2D
      include 'common.2D'

      call check_limits_2D
      call rebuild_cells_2D
      if (i_microsph .eq. 1) then
         call wall_function
         call color_function
         call norm_function
         call div_function
      endif
      if (iRiemannSolver .eq. 1) then
         call ac_Conservative_2D
      else
         call ac_2D
      endif
      if (i_microsph .eq. 1) then
         call wall_restore
         call fcurv_function
         call cohesion_function
      endif
      if (iRiemannSolver .eq. 1) then
         call correct_Conservative_2D
      else
         call correct_2D
      endif
      end
