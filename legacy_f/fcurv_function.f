c     fcurv_function -- the surface-tension force per unit volume
c     F = sigma k n (thesis Eq. 17, spec microsph.md 2 item 4) of every
c     fluid particle, and its acceleration F/rho added to the SPH
c     acceleration of the particles still in the domain (ax, az and the
c     rates udot, wdot of ac_2D).
      subroutine fcurv_function
      include 'common.2D'
      integer i

      do i = nb + 1, np
         fst_x(i) = sigma_st*curv(i)*anx(i)
         fst_z(i) = sigma_st*curv(i)*anz(i)
         if (iflag(i) .eq. 1) then
            ax(i) = ax(i) + fst_x(i)/rhop(i)
            az(i) = az(i) + fst_z(i)/rhop(i)
            udot(i) = ax(i)
            wdot(i) = az(i)
         endif
      enddo
      end
