      subroutine hydrostatic_2D(z, Zs, rho, p, pmass)
c     ------------------------------------------------------------------
c     Hydrostatic state of a fluid particle at height z below the free
c     surface Zs (particle-generation.md 6.1), with the legacy rounding:
c       rho0*g in single, times (Zs - z) in double, / B, + 1, double
c       power to the widened single 1/7, times rho0, one rounding;
c       p = B*((rho/rho0)**gamma - 1) in single (real power);
c       m = ((m_f*rho)*dx)*dz in double, rounded once.
c     g is g_hyd: 9.81, or -gz of the Micro-SPH block (with gz = 0
c     every particle gets rho0 and p = 0).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision z, Zs
      real rho, p, pmass

      rho = real(rho0*(1.+rho0*g_hyd*(Zs-z)/B)**expont, 4)
      p = B*((rho/rho0)**gamma - 1.)
      pmass = real(vnorm_mass*rho*dx*dz, 4)
      end
