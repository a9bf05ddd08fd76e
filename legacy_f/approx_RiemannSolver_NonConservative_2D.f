c     approx_RiemannSolver_NonConservative_2D -- the interface state of
c     a fluid-fluid pair for the non-conservative (Parshikov)
c     formulation: pair frame, rotation of the left (i) and right (j)
c     states, energy states from the thermal energies eij, eji, then the
c     shared core riemann_star_2D.  Spec riemann-and-corrections.md
c     4.1-4.3, 6.2.
      subroutine approx_RiemannSolver_NonConservative_2D(drx, drz, rr2,
     &     uij, wij, rhoij, eij, uji, wji, rhoji, eji, ua, wa, rhoa, pa)
      include 'common.2D'
      real(kind_p) drx, drz
      real rr2, uij, wij, rhoij, eij, uji, wji, rhoji, eji
      real ua, wa, rhoa, pa
      real rinv, sth, cth, uL, wL, uR, wR, EL, ER, u0, w0, u0R, Ea

      rinv = 1./sqrt(rr2)
      sth = -(drz*rinv)
      cth = -(drx*rinv)
      uL = uij*cth + wij*sth
      wL = -(uij*sth) + wij*cth
      uR = uji*cth + wji*sth
      wR = -(uji*sth) + wji*cth
      EL = rhoij*(eij + 0.5*(uL*uL + wL*wL))
      ER = rhoji*(eji + 0.5*(uR*uR + wR*wR))
      u0 = 0.5*(uij + uji)
      w0 = 0.5*(wij + wji)
      u0R = u0*cth + w0*sth
      call riemann_star_2D(cth, sth, uL, wL, rhoij, EL, uR, wR, rhoji,
     &     ER, u0R, ua, wa, rhoa, pa, Ea)
      end
