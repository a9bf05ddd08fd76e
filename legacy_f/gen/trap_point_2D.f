      subroutine trap_point_2D(x, z)
c     ------------------------------------------------------------------
c     One trapezoid face point, and with Dalrymple BC its companion
c     (x + dx/2, z + dz/2) (spec moving-boundaries.md 8.5).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision x, z

      call add_particle(x, z)
      if (IBC .ne. 1) call add_particle(x + dx/2., z + dz/2.)
      end
