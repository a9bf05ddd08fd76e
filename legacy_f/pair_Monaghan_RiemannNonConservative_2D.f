c     pair_Monaghan_RiemannNonConservative_2D -- one visited pair (i, j)
c     of the non-conservative Riemann formulation (Parshikov) with
c     repulsive boundaries: a fluid-fluid pair exchanges the Riemann
c     pressure, density and energy rates (states first order or MUSCL,
c     muscl_2D), the u, w, rho, e gradient sums, the viscous terms, XSPH
c     and vorticity; fluid-boundary pairs are those of pair_Monaghan_2D.
c     Called by celij_/self_BC_Monaghan_RiemannNonConservative_2D once
c     the pair passed the distance test.  Spec
c     riemann-and-corrections.md 6.1-6.3 (tensile factor: 11 #7, not
c     computed since it is never used).
      subroutine pair_Monaghan_RiemannNonConservative_2D(i, j, drx,
     &     drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz, xbar, zbar, dix, diz, djx, djz
      real rr2
      real dux, dwz, frx, frz, Wab, rhobar, robar, cbar, dot
      real uij, wij, rhoij, eij, uji, wji, rhoji, eji
      real xli, xlj, ua, wa, rhoa, pa, roi, roj
      real vkj, vlj, vki, vli, gx, gz, gxj, gzj, drho, dte
      real termi, termj, di, dj, fxi, fxj, vri, vrj

      if (i .le. nb .or. j .le. nb) then
         call pair_Monaghan_2D(i, j, drx, drz, rr2)
         return
      endif

      dux = up(i) - up(j)
      dwz = wp(i) - wp(j)
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)

      rhobar = 0.5*(rhop(i) + rhop(j))
      robar  = 2./(rhop(i) + rhop(j))
      cbar   = 0.5*(cs(i) + cs(j))
      dot    = drx*dux + drz*dwz
      visc_dt = max(dot/(rr2 + eta2), visc_dt)

c     ---- left / right states (6.2) ----
      if (iTVD .eq. 1) then
         xbar = 0.5*(xp(i) + xp(j))
         zbar = 0.5*(zp(i) + zp(j))
         dix = xbar - xp(i)
         diz = zbar - zp(i)
         djx = -(xbar - xp(j))
         djz = -(zbar - zp(j))
         call muscl_2D(up(i), up(j), dudx_o(i), dudz_o(i), dudx_o(j),
     &        dudz_o(j), dix, diz, djx, djz, xli, xlj)
         uij = up(i) + xli
         uji = up(j) - xlj
         call muscl_2D(wp(i), wp(j), dwdx_o(i), dwdz_o(i), dwdx_o(j),
     &        dwdz_o(j), dix, diz, djx, djz, xli, xlj)
         wij = wp(i) + xli
         wji = wp(j) - xlj
         call muscl_2D(TEp(i), TEp(j), dTEdx_o(i), dTEdz_o(i),
     &        dTEdx_o(j), dTEdz_o(j), dix, diz, djx, djz, xli, xlj)
         eij = TEp(i) + xli
         eji = TEp(j) - xlj
         call muscl_2D(rhop(i), rhop(j), drhodx_o(i), drhodz_o(i),
     &        drhodx_o(j), drhodz_o(j), dix, diz, djx, djz, xli, xlj)
         rhoij = rhop(i) + xli
         rhoji = rhop(j) - xlj
      else
         uij = up(i)
         wij = wp(i)
         rhoij = rhop(i)
         eij = TEp(i)
         uji = up(j)
         wji = wp(j)
         rhoji = rhop(j)
         eji = TEp(j)
      endif
      call approx_RiemannSolver_NonConservative_2D(drx, drz, rr2,
     &     uij, wij, rhoij, eij, uji, wji, rhoji, eji, ua, wa, rhoa, pa)

c     ---- pressure (6.1 steps 2-3) ----
      vkj = (pVol(j)*2.)*frx
      vlj = (pVol(j)*2.)*frz
      vki = (pVol(i)*2.)*frx
      vli = (pVol(i)*2.)*frz
      roi = 1./rhop(i)
      roj = 1./rhop(j)
      ax(i) = ax(i) - (pa*vkj)*roi
      az(i) = az(i) - (pa*vlj)*roi
      ax(j) = ax(j) + (pa*vki)*roj
      az(j) = az(j) + (pa*vli)*roj

c     ---- gradient sums u, w, rho, e (algorithm.md 17.6) ----
      gx = pVol(j)*frx
      gz = pVol(j)*frz
      dudx(i) = dudx(i) - dux*gx
      dudz(i) = dudz(i) - dux*gz
      dwdx(i) = dwdx(i) - dwz*gx
      dwdz(i) = dwdz(i) - dwz*gz
      gxj = pVol(i)*frx
      gzj = pVol(i)*frz
      dudx(j) = dudx(j) - dux*gxj
      dudz(j) = dudz(j) - dux*gzj
      dwdx(j) = dwdx(j) - dwz*gxj
      dwdz(j) = dwdz(j) - dwz*gzj
      drho = rhop(i) - rhop(j)
      drhodx(i) = drhodx(i) - drho*gx
      drhodz(i) = drhodz(i) - drho*gz
      drhodx(j) = drhodx(j) - drho*gxj
      drhodz(j) = drhodz(j) - drho*gzj
      dte = TEp(i) - TEp(j)
      dTEdx(i) = dTEdx(i) - dte*gx
      dTEdz(i) = dTEdz(i) - dte*gz
      dTEdx(j) = dTEdx(j) - dte*gxj
      dTEdz(j) = dTEdz(j) - dte*gzj

c     ---- viscosity (its energy terms are discarded) ----
      call viscosity_2D(i, j, drx, drz, rr2, dux, dwz, frx, frz,
     &     dot, rhobar, robar, cbar, termi, termj)

c     ---- continuity and energy (6.1 steps 6-7) ----
      di = (ua - up(j))*vki + (wa - wp(j))*vli
      dj = (ua - up(i))*vkj + (wa - wp(i))*vlj
      ar(i) = ar(i) - rhop(i)*dj
      ar(j) = ar(j) + rhop(j)*di
      aTE(i) = aTE(i) - (pa*dj)*roi
      aTE(j) = aTE(j) + (pa*di)*roj

c     ---- XSPH and vorticity (algorithm.md 17.5 steps 14-15) ----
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
      end
