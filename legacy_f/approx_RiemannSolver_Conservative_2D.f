c     approx_RiemannSolver_Conservative_2D -- the interface state of a
c     fluid-fluid pair for the conservative (Vila) formulation: pair
c     frame, rotation of the left (i) and right (j) states, the total
c     energy densities Eij, Eji as the energy states, the shared core
c     riemann_star_2D; also returns the frame velocity (u0, w0).  Spec
c     riemann-and-corrections.md 4.1-4.3, 7.3 step 2.
      subroutine approx_RiemannSolver_Conservative_2D(drx, drz, rr2,
     &     uij, wij, rhoij, Eij, uji, wji, rhoji, Eji, ua, wa, rhoa, pa,
     &     Ea, u0, w0)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, uij, wij, rhoij, Eij, uji, wji, rhoji, Eji
      real ua, wa, rhoa, pa, Ea, u0, w0
      real rinv, sth, cth, uL, wL, uR, wR, u0R

      rinv = 1./sqrt(rr2)
      sth = -(drz*rinv)
      cth = -(drx*rinv)
      uL = uij*cth + wij*sth
      wL = -(uij*sth) + wij*cth
      uR = uji*cth + wji*sth
      wR = -(uji*sth) + wji*cth
      u0 = 0.5*(uij + uji)
      w0 = 0.5*(wij + wji)
      u0R = u0*cth + w0*sth
      call riemann_star_2D(cth, sth, uL, wL, rhoij, Eij, uR, wR, rhoji,
     &     Eji, u0R, ua, wa, rhoa, pa, Ea)
      end
