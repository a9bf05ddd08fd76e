c     movingGate_2D -- moves the gate particles ngate_ini..ngate_end
c     by (VX, VZ) dt once the start-of-step time reaches t_gate, their
c     z capped at zmax_ini, and gives them the gate velocity.
c     Spec moving-boundaries.md 6.1.
      subroutine movingGate_2D
      include 'common.2D'
      integer i

      do i = ngate_ini, ngate_end
         if (time .ge. tgate) then
            xp(i) = xp(i) + VXgate*dt
            zp(i) = min(zp(i) + VZgate*dt, real(zmax_ini, kind_p))
            up(i) = VXgate
            wp(i) = VZgate
         endif
      enddo
      end
