c     pair_Monaghan_RiemannConservative_2D -- one visited pair (i, j)
c     of the conservative Riemann formulation (Vila) with repulsive
c     boundaries: a fluid-fluid pair exchanges the flux of the Riemann
c     interface state (states first order or MUSCL, muscl_2D) as
c     momentum, mass, volume and total-energy rates, the rho, rho*u,
c     rho*w, E gradient sums (gradients_calc_Conservative_2D), the
c     laminar term, XSPH and vorticity; a fluid-boundary pair gives the
c     fluid particle the wall force times its density, nothing else.
c     Called by celij_/self_BC_Monaghan_RiemannConservative_2D once the
c     pair passed the distance test.  Spec riemann-and-corrections.md
c     7.3, 7.4 (tensile factor: 11 #7, not computed since unused).
      subroutine pair_Monaghan_RiemannConservative_2D(i, j, drx,
     &     drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz, mdrx, mdrz, xbar, zbar, dix, diz, djx, djz
      real rr2
      real dux, dwz, frx, frz, Wab, rhobar, robar, cbar, dot
      real drho, dru, drw, dEt, rui, ruj, rwi, rwj
      real uij, wij, rhoij, Eij, uji, wji, rhoji, Eji
      real xlui, xluj, xlwi, xlwj, xlEi, xlEj, xli, xlj
      real ua, wa, rhoa, pa, Ea, u0, w0
      real pixx, pixz, pizx, pizz, vkj, vlj, vki, vli
      real termi, termj, di, dj, dvi, dvj, fxi, fxj, vri, vrj
      real fxbp, fzbp

      dux = up(i) - up(j)
      dwz = wp(i) - wp(j)
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)

      rhobar = 0.5*(rhop(i) + rhop(j))
      robar  = 2./(rhop(i) + rhop(j))
      cbar   = 0.5*(cs(i) + cs(j))
      dot    = drx*dux + drz*dwz
      visc_dt = max(dot/(rr2 + eta2), visc_dt)

      if (i .gt. nb .and. j .gt. nb) then
c        ---- fluid - fluid: differences (7.3 step 1) ----
         rui = pMomx(i)/pVol(i)
         ruj = pMomx(j)/pVol(j)
         rwi = pMomz(i)/pVol(i)
         rwj = pMomz(j)/pVol(j)
         drho = rhop(i) - rhop(j)
         dru = rui - ruj
         drw = rwi - rwj
         dEt = Etot(i) - Etot(j)

c        ---- left / right states (7.3 step 2) ----
         if (iTVD .eq. 1) then
            xbar = 0.5*(xp(i) + xp(j))
            zbar = 0.5*(zp(i) + zp(j))
            dix = xbar - xp(i)
            diz = zbar - zp(i)
            djx = -(xbar - xp(j))
            djz = -(zbar - zp(j))
            call muscl_2D(rui, ruj, drudx_o(i), drudz_o(i),
     &           drudx_o(j), drudz_o(j), dix, diz, djx, djz, xlui, xluj)
            call muscl_2D(rwi, rwj, drwdx_o(i), drwdz_o(i),
     &           drwdx_o(j), drwdz_o(j), dix, diz, djx, djz, xlwi, xlwj)
            call muscl_2D(Etot(i), Etot(j), dEdx_o(i), dEdz_o(i),
     &           dEdx_o(j), dEdz_o(j), dix, diz, djx, djz, xlEi, xlEj)
            call muscl_2D(rhop(i), rhop(j), drhodx_o(i), drhodz_o(i),
     &           drhodx_o(j), drhodz_o(j), dix, diz, djx, djz, xli, xlj)
            rhoij = rhop(i) + xli
            rhoji = rhop(j) - xlj
            uij = up(i) + xlui/rhoij
            wij = wp(i) + xlwi/rhoij
            uji = up(j) - xluj/rhoji
            wji = wp(j) - xlwj/rhoji
            Eij = Etot(i) + xlEi
            Eji = Etot(j) - xlEj
         else
            uij = up(i)
            wij = wp(i)
            rhoij = rhop(i)
            Eij = Etot(i)
            uji = up(j)
            wji = wp(j)
            rhoji = rhop(j)
            Eji = Etot(j)
         endif
         call approx_RiemannSolver_Conservative_2D(drx, drz, rr2,
     &        uij, wij, rhoij, Eij, uji, wji, rhoji, Eji, ua, wa, rhoa,
     &        pa, Ea, u0, w0)

c        ---- flux tensor and momentum (7.3 steps 3-5) ----
         pixx = (rhoa*ua)*(ua - u0) + pa
         pixz = (rhoa*wa)*(ua - u0)
         pizx = (rhoa*ua)*(wa - w0)
         pizz = (rhoa*wa)*(wa - w0) + pa
         vkj = (pVol(j)*2.)*frx
         vlj = (pVol(j)*2.)*frz
         vki = (pVol(i)*2.)*frx
         vli = (pVol(i)*2.)*frz
         ax(i) = ax(i) - (pixx*vkj + pixz*vlj)
         az(i) = az(i) - (pizx*vkj + pizz*vlj)
         ax(j) = ax(j) + (pixx*vki + pixz*vli)
         az(j) = az(j) + (pizx*vki + pizz*vli)

         call gradients_calc_Conservative_2D(i, j, frx, frz, drho, dru,
     &        drw, dEt)

         call viscosity_2D(i, j, drx, drz, rr2, dux, dwz, frx, frz,
     &        dot, rhobar, robar, cbar, termi, termj)

c        ---- mass, volume, energy (7.3 steps 8-10) ----
         di = (ua - u0)*vki + (wa - w0)*vli
         dj = (ua - u0)*vkj + (wa - w0)*vlj
         ar(i) = ar(i) - rhoa*dj
         ar(j) = ar(j) + rhoa*di
         dvi = dux*frx + dwz*frz
         dvj = dux*frx + dwz*frz
         aVol(i) = aVol(i) - dvi*pVol(j)
         aVol(j) = aVol(j) - dvj*pVol(i)
         aTE(i) = aTE(i) - (Ea*dj + pa*(ua*vkj + wa*vlj))
         aTE(j) = aTE(j) + (Ea*di + pa*(ua*vki + wa*vli))

c        ---- XSPH and vorticity (algorithm.md 17.5 steps 14-15) ----
         fxi = pm(j)*Wab*robar
         xcor(i) = xcor(i) - dux*fxi
         zcor(i) = zcor(i) - dwz*fxi
         fxj = pm(i)*Wab*robar
         xcor(j) = xcor(j) + dux*fxj
         zcor(j) = zcor(j) + dwz*fxj

         if (iSnapshot .eq. 1 .and. i_vort .eq. 1) then
            vri = pm(j)/rhop(i)
            vort_a(i) = vort_a(i) + dwz*frx*vri
            vort_b(i) = vort_b(i) + dux*frz*vri
            vrj = pm(i)/rhop(j)
            vort_a(j) = vort_a(j) + dwz*frx*vrj
            vort_b(j) = vort_b(j) + dux*frz*vrj
         endif

      else if (i .gt. nb) then
c        ---- fluid i, boundary j (7.4): no wall friction ----
         call monaghanBC_2D(i, j, drx, drz, dux, dwz, fxbp, fzbp)
         ax(i) = ax(i) + fxbp*rhop(i)
         az(i) = az(i) + fzbp*rhop(i)

      else
c        ---- boundary i, fluid j ----
         mdrx = -drx
         mdrz = -drz
         call monaghanBC_2D(j, i, mdrx, mdrz, -dux, -dwz, fxbp, fzbp)
         ax(j) = ax(j) + fxbp*rhop(j)
         az(j) = az(j) + fzbp*rhop(j)
      endif
      end
