      subroutine dalrymple_row_2D(ilast, zb, dzo, t)
c     ------------------------------------------------------------------
c     One horizontal wall of dynamic boundary particles, two staggered
c     layers (particle-generation.md 3.1, the BOX floor): the inner
c     layer (i*dx, zb + (i*dx)*t), i = 1..ilast, then the outer layer
c     ((i+1/2)*dx, zb + (i*dx)*t + dzo), i = 0..N-1, all in double.
c       floor:   zb = -0, dzo = -dz/2, t = tan(beta)  (adding -0 and
c                -dz/2 gives exactly the legacy h_i and h_i - dz/2,
c                signed zeros included);
c       ceiling: zb = L*dz, dzo = +dz/2, t = 0 (docs/microsph.md).
c     ilast is N-1, or N with x-periodicity.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer ilast
      double precision zb, dzo
      real t
      integer i

      do i = 1, ilast
         call add_particle(i*dx, zb + (i*dx)*t)
      end do
      do i = 0, ncx-1
         call add_particle((i+0.5)*dx, zb + (i*dx)*t + dzo)
      end do
      end
