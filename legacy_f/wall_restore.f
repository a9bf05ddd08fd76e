c     wall_restore -- wall_treatment adami or morris (docs/microsph.md
c     "Wall treatment"): after the force pass a second wall pass
c     (stage 2, wall_fix_2D) puts the fluid particles' continuity
c     rates and XSPH velocities back to the walls' prescribed velocity
c     (only the viscous and pressure terms see the extrapolated one),
c     then every boundary particle
c     gets its prescribed velocity back (wall_function gave the pass
c     the extrapolated one) and a zero density rate, so that the step
c     routines integrate nothing for it (its density is set from the
c     fluid at every force evaluation: nothing to clip, nothing that
c     can ratchet).
      subroutine wall_restore
      include 'common.2D'
      integer ib

      if (i_wall .lt. 1) return
      i_wall_stage = 2
      call cell_pairs_2D(10)
      i_wall_stage = 1
      do ib = 1, nb
         up(ib) = wall_u0(ib)
         wp(ib) = wall_w0(ib)
         rdot(ib) = 0.
      enddo
      end
