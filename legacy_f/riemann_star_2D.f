c     riemann_star_2D -- the shared core of the approximate Riemann
c     solvers: from the left/right states in the pair frame (rotated
c     velocities, density, total energy density) the Tait star state,
c     the wave speeds, the HLLC state sampled at x/t = u0R, rotated
c     back to the global frame (cth, sth = the pair direction), and its
c     pressure.  Spec riemann-and-corrections.md 4.4-4.7.
      subroutine riemann_star_2D(cth, sth, uL, wL, rhoL, EL, uR, wR,
     &     rhoR, ER, u0R, ua, wa, rhoa, pa, Ea)
      include 'common.2D'
      real cth, sth, uL, wL, rhoL, EL, uR, wR, rhoR, ER, u0R
      real ua, wa, rhoa, pa, Ea
      real presL, cL, presR, cR, ustar, cstar, s, rhostar, pstar
      real d, qL, qR
      real SL, SR, Sst, Q, xmu, xmw, ut, wt, rho, E, cdum

      call EoS_Tait_2D(rhoL, presL, cL)
      call EoS_Tait_2D(rhoR, presR, cR)
      ustar = 0.5*(uL + uR) + (cL - cR)/(gamma - 1.)
      cstar = 0.5*(cL + cR) + (0.25*(gamma - 1.))*(uL - uR)
      s = (cstar/cs0)**(1./3.)
      rhostar = s*rho0
      pstar = B*(s**i_gamma - 1.)

      if (pstar .lt. presL) then
         qL = 1.
      else if (pstar .gt. presL) then
         d = rhoL - rhostar
         if (d .gt. 0.) then
            qL = sqrt(((rhostar/rhoL)*(pstar - presL))/d)/cL
         else
            qL = 1.
         endif
      else
         qL = 1.
      endif
      if (pstar .lt. presR) then
         qR = 1.
      else if (pstar .gt. presR) then
         d = rhoR - rhostar
         if (d .gt. 0.) then
            qR = sqrt(((rhostar/rhoR)*(pstar - presR))/d)/cR
         else
            qR = 1.
         endif
      else
         qR = 1.
      endif
      SL = uL - cL*qL
      SR = uR + cR*qR
      Sst = ustar

      if (SL .gt. u0R) then
         rho = rhoL
         ut = uL
         wt = wL
         E = EL
      else if (Sst .ge. u0R) then
         Q = rhoL*((SL - uL)/(SL - Sst))
         rho = Q
         xmu = Sst*Q
         xmw = wL*Q
         E = Q*(EL/rhoL + (Sst - uL)*(Sst + presL/(rhoL*(SL - uL))))
         ut = xmu/rho
         wt = xmw/rho
      else if (SR .ge. u0R) then
         Q = rhoR*((SR - uR)/(SR - Sst))
         rho = Q
         xmu = Sst*Q
         xmw = wR*Q
         E = Q*(ER/rhoR + (Sst - uR)*(Sst + presR/(rhoR*(SR - uR))))
         ut = xmu/rho
         wt = xmw/rho
      else if (SR .lt. u0R) then
         rho = rhoR
         ut = uR
         wt = wR
         E = ER
      else
         rho = rhoL
         ut = uL
         wt = wL
         E = EL
         call error_2D('Riemann solver', 0, 'Riemann solver',
     &        'non-finite pair state (spec riemann-and-corrections.md'
     &        //' 4.6, 11 #3)')
      endif

      rhoa = rho
      ua = ut*cth - wt*sth
      wa = ut*sth + wt*cth
      Ea = E
      call EoS_Tait_2D(rhoa, pa, cdum)
      end
