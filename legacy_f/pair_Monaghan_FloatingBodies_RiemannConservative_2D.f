c     pair_Monaghan_FloatingBodies_RiemannConservative_2D -- one visited
c     pair (i, j) of the conservative Riemann formulation with floating
c     bodies: a fluid-fluid pair is that of
c     pair_Monaghan_RiemannConservative_2D; a fluid-boundary pair gives
c     the fluid the body-aware wall force times its density and a body
c     particle the reaction times the fluid's integrated mass M (no wall
c     viscosity); body-body contacts as pair_Monaghan_FloatingBodies_2D.
c     Spec floating-bodies.md 3.3, 3.4 (conservative), 4.
      subroutine pair_Monaghan_FloatingBodies_RiemannConservative_2D(i,
     &     j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz, mdrx, mdrz
      real rr2
      real dux, dwz, frx, frz, Wab, dot, fxbp, fzbp

      if (i .gt. nb .and. j .gt. nb) then
         call pair_Monaghan_RiemannConservative_2D(i, j, drx, drz, rr2)
         return
      endif

      dux = up(i) - up(j)
      dwz = wp(i) - wp(j)
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      dot = drx*dux + drz*dwz
      visc_dt = max(dot/(rr2 + eta2), visc_dt)

      if (i .gt. nb) then
c        ---- fluid i, boundary j ----
         call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &        fxbp, fzbp)
         ax(i) = ax(i) + fxbp*rhop(i)
         az(i) = az(i) + fzbp*rhop(i)
         if (j .gt. nbfm) then
            ax(j) = ax(j) - fxbp*rhoVol(i)
            az(j) = az(j) - fzbp*rhoVol(i)
         endif

      else if (j .gt. nb) then
c        ---- boundary i, fluid j ----
         mdrx = -drx
         mdrz = -drz
         call monaghanBC_FloatingBodies_2D(j, i, mdrx, mdrz, -dux,
     &        -dwz, fxbp, fzbp)
         ax(j) = ax(j) + fxbp*rhop(j)
         az(j) = az(j) + fzbp*rhop(j)
         if (i .gt. nbfm) then
            ax(i) = ax(i) - fxbp*rhoVol(j)
            az(i) = az(i) - fzbp*rhoVol(j)
         endif

      else if (i .gt. nbfm .and. j .gt. nbfm) then
c        ---- body - body contact (floating-bodies.md 3.3) ----
         if (num_FB .gt. 1 .and. ibody(i) .ne. ibody(j)) then
            call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &           fxbp, fzbp)
            ax(i) = ax(i) + fxbp*pm(j)
            az(i) = az(i) + fzbp*pm(j)
            ax(j) = ax(j) - fxbp*pm(j)
            az(j) = az(j) - fzbp*pm(j)
         endif

      else if (i .gt. nbfm) then
         call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &        fxbp, fzbp)
         ax(i) = ax(i) + fxbp*pm(j)
         az(i) = az(i) + fzbp*pm(j)

      else if (j .gt. nbfm) then
         mdrx = -drx
         mdrz = -drz
         call monaghanBC_FloatingBodies_2D(j, i, mdrx, mdrz, -dux,
     &        -dwz, fxbp, fzbp)
         ax(j) = ax(j) + fxbp*pm(i)
         az(j) = az(j) + fzbp*pm(i)
      endif
      end
