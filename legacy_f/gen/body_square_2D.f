      subroutine body_square_2D(k, xBL, zBL, bx, bz, ct, st)
c     ------------------------------------------------------------------
c     Particles of the square (rectangular) floating body k (spec
c     particle-generation.md 4, "Floating body, square"): one layer,
c     four sides (left up, top to the right, right down, bottom to the
c     left) on the dx, dz grid from the typed corner (xBL, zBL) and
c     sizes bx, bz; running single coordinates, each step summed in
c     double; every corner appears twice.  Each point is rotated
c     about the centre (body_point_2D).  Monaghan BC: each side is an
c     open chain with self-linked ends (link_chain_2D).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k
      real xBL, zBL, bx, bz, ct, st
      integer N1, N2, L1, L2, j, ia
      real x, z

      N1 = nint(xBL/dx) + 1
      N2 = nint((xBL + bx)/dx) + 1
      L1 = nint(zBL/dz) + 1
      L2 = nint((zBL + bz)/dz) + 1
      x = real((N1 - 1)*dx, 4)
      z = real((L1 - 1)*dz, 4)
      if (z .lt. zBL) z = zBL
      z = real(z - dz, 4)
c --- left side, upwards
      ia = np + 1
      do j = 1, L2 - L1 + 1
         z = real(z + dz, 4)
         call body_point_2D(k, x, z, fb_xc(k), fb_zc(k), ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- top, to the right
      ia = np + 1
      x = real(x - dx, 4)
      do j = 1, N2 - N1 + 1
         x = real(x + dx, 4)
         call body_point_2D(k, x, z, fb_xc(k), fb_zc(k), ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- right side, downwards
      ia = np + 1
      z = real(z + dz, 4)
      do j = 1, L2 - L1 + 1
         z = real(z - dz, 4)
         call body_point_2D(k, x, z, fb_xc(k), fb_zc(k), ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- bottom, to the left
      ia = np + 1
      x = real(x + dx, 4)
      do j = 1, N2 - N1 + 1
         x = real(x - dx, 4)
         call body_point_2D(k, x, z, fb_xc(k), fb_zc(k), ct, st)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
      end
