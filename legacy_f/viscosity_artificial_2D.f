c     viscosity_artificial_2D -- Monaghan artificial viscosity for the
c     pair (i, j): adds -m_j Pi grad W to particle i and +m_i Pi grad W
c     to particle j and returns the energy terms termi, termj.
c     Spec algorithm.md 5.5 and 17.7 (alpha = visc_pair: viscos_val, or
c     the pair's Micro-SPH phase value); (frxj, frzj) = j's gradient
c     (riemann-and-corrections.md 3.2).
      subroutine viscosity_artificial_2D(i, j, drx, drz, rr2, dux, dwz,
     &     frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &     termj)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2, dux, dwz, frx, frz, frxj, frzj, dot, rhobar, robar, cbar
      real termi, termj
      real amubar, pi_visc

      if (dot .le. 0.) then
         amubar  = h*dot/(rr2 + eta2)
         pi_visc = -(visc_pair*cbar*amubar/rhobar)
      else
         pi_visc = 0.
      endif
      ax(i) = ax(i) - pm(j)*pi_visc*frx
      az(i) = az(i) - pm(j)*pi_visc*frz
      ax(j) = ax(j) + pm(i)*pi_visc*frxj
      az(j) = az(j) + pm(i)*pi_visc*frzj
      termi = 0.5*pi_visc*(frx*dux + frz*dwz)
      termj = 0.5*pi_visc*(frxj*dux + frzj*dwz)
      end
