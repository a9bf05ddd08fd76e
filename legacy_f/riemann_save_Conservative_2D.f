c     riemann_save_Conservative_2D -- the start-of-step copies of
c     particle i for the conservative step routines.  Spec
c     riemann-and-corrections.md 7.7 step 2.
      subroutine riemann_save_Conservative_2D(i)
      include 'common.2D'
      integer i

      xo(i)   = xp(i)
      zo(i)   = zp(i)
      uo(i)   = up(i)
      wo(i)   = wp(i)
      po(i)   = p(i)
      rhoo(i) = rhop(i)
      TEo(i)  = TEp(i)
      pVolo(i) = pVol(i)
      rhoVolo(i) = rhoVol(i)
      pMomxo(i) = pMomx(i)
      pMomzo(i) = pMomz(i)
      EtotVolo(i) = EtotVol(i)
      end
