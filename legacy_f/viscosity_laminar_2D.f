c     viscosity_laminar_2D -- laminar viscosity of Lo and Shao for the
c     pair (i, j) (nu = visc_pair: viscos_val, or the pair's Micro-SPH
c     phase value).  Spec algorithm.md 5.5 and 17.7:
c     (frxj, frzj) = j's gradient (riemann-and-corrections.md 3.2);
c     the factor K is formed in the XZ kind and stored once in single.
      subroutine viscosity_laminar_2D(i, j, drx, drz, rr2, dux, dwz,
     &     frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &     termj)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2, dux, dwz, frx, frz, frxj, frzj, dot, rhobar, robar, cbar
      real termi, termj
      real temp_i, temp_j

      temp_i = 2.*visc_pair*robar*((drx*frx + drz*frz)/(rr2 + eta2))
      if (frxj .eq. frx .and. frzj .eq. frz) then
         temp_j = temp_i
      else
         temp_j = 2.*visc_pair*robar*((drx*frxj + drz*frzj)
     &        /(rr2 + eta2))
      endif
      ax(i) = ax(i) + pm(j)*temp_i*dux
      az(i) = az(i) + pm(j)*temp_i*dwz
      ax(j) = ax(j) - pm(i)*temp_j*dux
      az(j) = az(j) - pm(i)*temp_j*dwz
      termi = -(0.5*temp_i*(dux*dux + dwz*dwz))
      termj = -(0.5*temp_j*(dux*dux + dwz*dwz))
      end
