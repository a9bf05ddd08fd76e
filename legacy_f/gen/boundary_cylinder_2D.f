      subroutine boundary_cylinder_2D
c     ------------------------------------------------------------------
c     Micro-SPH cylinders (docs/microsph.md, "Deck extension"; spec
c     microsph.md 5: Dalrymple two-layer walls around cylinders): for
c     each cylinder of the deck block, in deck order, right after the
c     ceiling (fixed boundaries, u = w = 0):
c       ring 1 on r = R:        n1 = nint(2 pi R/dx) points,
c                               angles 2 pi j/n1, j = 0..n1-1;
c       ring 2 on r = R - dx/2: n2 = nint(2 pi (R - dx/2)/dx) points,
c                               angles 2 pi (j+1/2)/n2, j = 0..n2-1
c     (cylinder_ring_2D).  msph_geom_box has checked R >= dx and that
c     the cylinder lies inside the box.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k

      do k = 1, ms_ncyl
         gen_item = 'cylinder'
         gen_line = ms_cln(k)
         write(6,*) ' cylinder ', k, ' starts at ', np+1
         call cylinder_ring_2D(k, ms_cyl(3, k), 0.d0)
         call cylinder_ring_2D(k, ms_cyl(3, k) - dx/2., 0.5d0)
      end do
      if (ms_ncyl .gt. 0) nbf = np
      end
