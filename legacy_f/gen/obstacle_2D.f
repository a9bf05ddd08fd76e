      subroutine obstacle_2D
c     ------------------------------------------------------------------
c     Obstacle sub-block (spec deck-format.md 4.2): the shape, then
c     the rectangular block (rect_obstacle_2D) or the trapezoid
c     (trapezoid_2D).  i_lasttrap remembers whether the last obstacle
c     was a trapezoid (only then does the fill avoid trapezoids).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer ishape

      it = 'obstacle shape'
      write(6,'(A)') ' Obstacle: 1 = rectangular block, 2 = trapezoid'
      call deck_read('I', trim(it))
      ishape = dk_vi(1)
      write(6,*) ishape
      if (ishape .eq. 1) then
         call rect_obstacle_2D
         i_lasttrap = 0
      else if (ishape .eq. 2) then
         call trapezoid_2D(dk_ln(1))
         i_lasttrap = 1
      else
         call gen_fail(dk_ln(1), trim(it), 'answer '//
     &        trim(fmt_int(ishape))//' is not 1 or 2 (legacy stop)')
      endif
      end
