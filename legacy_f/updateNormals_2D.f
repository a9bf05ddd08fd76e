c     updateNormals_2D -- normal, tangent and the spacings to the two
c     linked neighbours of repulsive boundary particles n1..n2, from
c     their positions (a link to the particle itself is replaced by
c     the mirror image of the other neighbour, x_P = x_b - (x_Q - x_b)
c     or x_Q = x_b + (x_b - x_P)).  All in single, the
c     positions rounded to single first also in double-XZ builds.
c     Spec algorithm.md 7.2, particle-generation.md 3.2,
c     floating-bodies.md 5 step 13.
      subroutine updateNormals_2D(n1, n2)
      include 'common.2D'
      integer n1, n2
      integer ib, ip, iq
      real dxf, dzf, dxb, dzb, dxs, dzs, rn, xb, zb, xpp, zpp, xq, zq

      do ib = n1, n2
         ip = iBP_prev(ib)
         iq = iBP_next(ib)
         xb = xp(ib)
         zb = zp(ib)
         xpp = xp(ip)
         zpp = zp(ip)
         xq = xp(iq)
         zq = zp(iq)
         if (ip .eq. ib) then
            xpp = xb - (xq - xb)
            zpp = zb - (zq - zb)
         endif
         if (iq .eq. ib) then
            xq = xb + (xb - xpp)
            zq = zb + (zb - zpp)
         endif
         dxf = xq - xb
         dzf = zq - zb
         dxb = xb - xpp
         dzb = zb - zpp
         dxs = dxf + dxb
         dzs = dzf + dzb
         rn = sqrt(dxs*dxs + dzs*dzs)
         if (rn .gt. 0.) then
            xnb(ib) = -dzs/rn
            znb(ib) = dxs/rn
         else
            xnb(ib) = 0.
            znb(ib) = 0.
         endif
         tnx(ib) = znb(ib)
         tnz(ib) = -xnb(ib)
         deltap_fwd(ib) = sqrt(dxf*dxf + dzf*dzf)
         deltap_back(ib) = sqrt(dxb*dxb + dzb*dzb)
         if (deltap_fwd(ib) .eq. 0.) deltap_fwd(ib) = 0.001*h
         if (deltap_back(ib) .eq. 0.) deltap_back(ib) = 0.001*h
      enddo
      end
