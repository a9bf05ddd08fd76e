      subroutine body_antifer_2D(k, xmin, zmin, rb, nrow, ntop, ct,
     &     st)
c     ------------------------------------------------------------------
c     Particles of the Antifer (symmetric trapezoid) floating body k
c     (spec particle-generation.md 4, "Floating body, Antifer";
c     deck-format.md 5 for the snapped sizes): from the snapped
c     bottom-left corner (xmin, zmin) the sloping left side up (nrow+1
c     points, x advancing by rb/nrow per row, rb = r * bottom), the
c     top to the right (ntop+1 points), the sloping right side down
c     (nrow+1 points), the bottom to the left back towards the corner;
c     running single coordinates as for the square, each point
c     rotated about the snapped corner (body_point_2D).  Monaghan BC:
c     each side an open chain with self-linked ends.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k, nrow, ntop
      real xmin, zmin, rb, ct, st
      integer j, ia, nbot
      real x, z, s

      s = rb/real(nrow)
      x = xmin
      z = zmin
c --- left side, upwards
      ia = np + 1
      x = x - s
      z = real(z - dz, 4)
      do j = 1, nrow + 1
         x = x + s
         z = real(z + dz, 4)
         call body_point_2D(k, x, z, xmin, zmin, ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- top, to the right
      ia = np + 1
      x = real(x - dx, 4)
      do j = 1, ntop + 1
         x = real(x + dx, 4)
         call body_point_2D(k, x, z, xmin, zmin, ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- right side, downwards
      ia = np + 1
      x = x - s
      z = real(z + dz, 4)
      do j = 1, nrow + 1
         x = x + s
         z = real(z - dz, 4)
         call body_point_2D(k, x, z, xmin, zmin, ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- bottom, to the left
      ia = np + 1
      nbot = nint((x - xmin)/dx) + 1
      x = real(x + dx, 4)
      do j = 1, nbot
         x = real(x - dx, 4)
         call body_point_2D(k, x, z, xmin, zmin, ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
      end
