c     ini_Conservative_2D -- the start-up of the conservative state of
c     every particle (after its EoS): volume, mass M = m, momenta, total
c     energy density and V*E.  Spec riemann-and-corrections.md 7.1.
      subroutine ini_Conservative_2D
      include 'common.2D'
      integer i

      do i = 1, np
         pVol(i) = pm(i)/rhop(i)
         rhoVol(i) = pm(i)
         pMomx(i) = (pVol(i)*rhop(i))*up(i)
         pMomz(i) = (pVol(i)*rhop(i))*wp(i)
         Etot(i) = rhop(i)*(TEp(i) + 0.5*(up(i)*up(i) + wp(i)*wp(i)))
         EtotVol(i) = pVol(i)*Etot(i)
      enddo
      end
