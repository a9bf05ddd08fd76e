c     correct_Conservative_2D -- the body-force routine of the
c     conservative formulation: the pair sums become the rates of V, M,
c     P_u, P_w (with gravity M g) and V*E, and the advection velocity
c     u + XSPH.  Spec riemann-and-corrections.md 7.5.
      subroutine correct_Conservative_2D
      include 'common.2D'
      integer i
      real fl

      do i = nb + 1, np
         fl = real(iflag(i))
         Voldot(i) = pVol(i)*aVol(i)
         rdot(i) = pVol(i)*ar(i)
         udot(i) = pVol(i)*ax(i) + (rhoVol(i)*grx)*fl
         wdot(i) = pVol(i)*az(i) + (rhoVol(i)*grz)*fl
         TEdot(i) = pVol(i)*aTE(i)
      enddo
      do i = nb + 1, np
         xdot(i) = up(i) + ux(i)
         zdot(i) = wp(i) + wx(i)
      enddo
      end
