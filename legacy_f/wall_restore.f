c     wall_restore -- wall_treatment adami or morris (docs/microsph.md
c     "Wall treatment"): after the force pass every boundary particle
c     gets its prescribed velocity back (wall_function gave the pass
c     the extrapolated one) and a zero density rate, so that the step
c     routines integrate nothing for it (its density is set from the
c     fluid at every force evaluation: nothing to clip, nothing that
c     can ratchet).
      subroutine wall_restore
      include 'common.2D'
      integer ib

      if (i_wall .lt. 1) return
      do ib = 1, nb
         up(ib) = wall_u0(ib)
         wp(ib) = wall_w0(ib)
         rdot(ib) = 0.
      enddo
      end
