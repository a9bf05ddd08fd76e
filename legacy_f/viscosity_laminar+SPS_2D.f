c     viscosity_laminar_SPS_2D (file viscosity_laminar+SPS_2D.f) --
c     sub-particle-scale stress term followed by the laminar term for
c     the pair (i, j).  Spec algorithm.md 5.5 and 17.7; tau_xx, tau_xz,
c     tau_zz are the stresses divided by rho from correct_2D; (frxj,
c     frzj) = j's gradient (riemann-and-corrections.md 3.2).
      subroutine viscosity_laminar_SPS_2D(i, j, drx, drz, rr2, dux,
     &     dwz, frx, frz, frxj, frzj, dot, rhobar, robar, cbar, termi,
     &     termj)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2, dux, dwz, frx, frz, frxj, frzj, dot, rhobar, robar, cbar
      real termi, termj
      real taup_xx, taup_xz, taup_zz, sps_x, sps_z, spsj_x, spsj_z
      real temp_i, temp_j

      taup_xx = tau_xx(i) + tau_xx(j)
      taup_xz = tau_xz(i) + tau_xz(j)
      taup_zz = tau_zz(i) + tau_zz(j)
      sps_x = taup_xx*frx + taup_xz*frz
      sps_z = taup_xz*frx + taup_zz*frz
      spsj_x = taup_xx*frxj + taup_xz*frzj
      spsj_z = taup_xz*frxj + taup_zz*frzj
      ax(i) = ax(i) + pm(j)*sps_x
      az(i) = az(i) + pm(j)*sps_z
      ax(j) = ax(j) - pm(i)*spsj_x
      az(j) = az(j) - pm(i)*spsj_z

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
     &     - 0.5*(dux*sps_x + dwz*sps_z)
      termj = -(0.5*temp_j*(dux*dux + dwz*dwz))
     &     - 0.5*(dux*spsj_x + dwz*spsj_z)
      end
