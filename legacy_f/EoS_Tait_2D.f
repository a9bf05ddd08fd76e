c     EoS_Tait_2D -- Tait equation of state (spec algorithm.md 4, 17.3):
c     pressure and sound speed of density rho.  The integer power
c     (rho/rho0)**i_gamma is evaluated by binary exponentiation, which
c     for i_gamma = 7 is ((y*y**2)*y**4).
      subroutine EoS_Tait_2D(rho, pres, cson)
      include 'common.2D'
      real rho, pres, cson
      real ratio

      ratio = rho/rho0
      pres  = B*(ratio**i_gamma - 1.)
      cson  = cs0*(ratio*ratio*ratio)
      end
