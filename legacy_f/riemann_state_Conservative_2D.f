c     riemann_state_Conservative_2D -- particle i of the conservative
c     formulation after an update of V*E: total energy density, thermal
c     energy and the EoS.  Spec riemann-and-corrections.md 7.7 steps 5,
c     12; 7.8 step 10.
      subroutine riemann_state_Conservative_2D(i)
      include 'common.2D'
      integer i

      Etot(i) = EtotVol(i)/pVol(i)
      TEp(i) = Etot(i)/rhop(i) - 0.5*(up(i)*up(i) + wp(i)*wp(i))
      call EoS_Tait_2D(rhop(i), p(i), cs(i))
      end
