      subroutine normals_2D
c     ------------------------------------------------------------------
c     Normals of the Monaghan boundary particles for NORMALS.init
c     (particle-generation.md 3.2).  P = previous, Q = next neighbour;
c     a link to the particle itself is replaced by the mirror image of
c     the other neighbour (formed in double, then rounded).  Positions
c     rounded to single; d = (Q - i) + (i - P), n = (-d_z, d_x)/|d|,
c     all in single.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i, ip, iq
      real xi, zi, xpp, zpp, xq, zq, ddx, ddz, rn

      do i = 1, nb
         ip = iprev(i)
         iq = inext(i)
         xi = real(xp(i), 4)
         zi = real(zp(i), 4)
         if (ip .ne. i) then
            xpp = real(xp(ip), 4)
            zpp = real(zp(ip), 4)
         else
            xpp = real(2.*xp(i) - xp(iq), 4)
            zpp = real(2.*zp(i) - zp(iq), 4)
         endif
         if (iq .ne. i) then
            xq = real(xp(iq), 4)
            zq = real(zp(iq), 4)
         else
            xq = real(2.*xp(i) - xp(ip), 4)
            zq = real(2.*zp(i) - zp(ip), 4)
         endif
         ddx = (xq - xi) + (xi - xpp)
         ddz = (zq - zi) + (zi - zpp)
         rn = sqrt(ddx*ddx + ddz*ddz)
         if (rn .gt. 0.) then
            xnb(i) = -ddz/rn
            znb(i) = ddx/rn
         else
            xnb(i) = 0.
            znb(i) = 0.
         endif
      end do
      end
