c     gradients_calc_Conservative_2D -- the gradient sums of rho,
c     rho*u, rho*w and E of a fluid-fluid pair (i, j) of the
c     conservative formulation (the MUSCL slopes of the next force
c     evaluation), from the pair differences drho, dru, drw, dEt and
c     the kernel gradient (frx, frz).  Spec riemann-and-corrections.md
c     7.3 step 6.
      subroutine gradients_calc_Conservative_2D(i, j, frx, frz, drho,
     &     dru, drw, dEt)
      include 'common.2D'
      integer i, j
      real frx, frz, drho, dru, drw, dEt
      real gx, gz, gxj, gzj

      gx = pVol(j)*frx
      gz = pVol(j)*frz
      gxj = pVol(i)*frx
      gzj = pVol(i)*frz
      drhodx(i) = drhodx(i) - drho*gx
      drhodz(i) = drhodz(i) - drho*gz
      drhodx(j) = drhodx(j) - drho*gxj
      drhodz(j) = drhodz(j) - drho*gzj
      drudx(i) = drudx(i) - dru*gx
      drudz(i) = drudz(i) - dru*gz
      drudx(j) = drudx(j) - dru*gxj
      drudz(j) = drudz(j) - dru*gzj
      drwdx(i) = drwdx(i) - drw*gx
      drwdz(i) = drwdz(i) - drw*gz
      drwdx(j) = drwdx(j) - drw*gxj
      drwdz(j) = drwdz(j) - drw*gzj
      dEdx(i) = dEdx(i) - dEt*gx
      dEdz(i) = dEdz(i) - dEt*gz
      dEdx(j) = dEdx(j) - dEt*gxj
      dEdz(j) = dEdz(j) - dEt*gzj
      end
