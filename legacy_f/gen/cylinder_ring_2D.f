      subroutine cylinder_ring_2D(k, r, s)
c     ------------------------------------------------------------------
c     One ring of boundary particles of cylinder k (docs/microsph.md,
c     boundary_cylinder_2D): n = nint(2 pi r/dx) points at the angles
c     a_j = 2 pi (j+s)/n, j = 0..n-1, measured from +x anticlockwise,
c     at (XC + r cos a_j, ZC + r sin a_j).  Everything in double
c     precision, left to right as written, with pi = 4 atan(1d0) and
c     the libm cos and sin; the position is stored in double (and
c     rounded once more when IPART is written).  The C twin
c     (src_c/gen/cylinder_ring_2d.c) evaluates the same expressions in
c     the same order, so both place the points bit for bit alike.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k
      double precision r, s
      double precision pid, a
      integer j, n

      pid = 4.d0*atan(1.d0)
      n = nint(2.d0*pid*r/dx)
      do j = 0, n-1
         a = 2.d0*pid*(j+s)/n
         call add_particle(ms_cyl(1, k) + r*cos(a),
     &        ms_cyl(2, k) + r*sin(a))
      end do
      end
