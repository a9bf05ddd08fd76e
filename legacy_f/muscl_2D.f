c     muscl_2D -- MUSCL increments of one variable phi for the pair
c     (i, j): the slopes from the previous force evaluation's gradient
c     sums (gxi, gzi of i; gxj, gzj of j) along the offsets (dix, diz),
c     (djx, djz) of the pair mid-point, limited by limiter_betaMinMod_2D
c     against phij - phii.  Spec riemann-and-corrections.md 5.1.
      subroutine muscl_2D(phii, phij, gxi, gzi, gxj, gzj, dix, diz,
     &     djx, djz, xli, xlj)
      include 'common.2D'
      real phii, phij, gxi, gzi, gxj, gzj, xli, xlj
      real(kind_p) dix, diz, djx, djz
      real deli, delj, dphi

      deli = gxi*dix + gzi*diz
      delj = gxj*djx + gzj*djz
      dphi = phij - phii
      call limiter_betaMinMod_2D(deli, delj, dphi, xli, xlj)
      end
