c     ac_KC_2D -- the kernel correction after the pair loop of a force
c     evaluation: adds the self term W(0) m/rho to S and divides the
c     XSPH corrections of the fluid particles by S (none when S < 0.1).
c     Spec riemann-and-corrections.md 2 (after-loop steps 1-3), 8.
      subroutine ac_KC_2D
      include 'common.2D'
      integer i
      real f

      do i = nb + 1, np
         kc_sum(i) = kc_sum(i) + adh*pm(i)/rhop(i)
         if (kc_sum(i) .lt. 0.1) then
            f = 1.
         else
            f = 1./kc_sum(i)
         endif
         ux(i) = eps*xcor(i)*f
         wx(i) = eps*zcor(i)*f
      enddo
      end
