c     pair_Dalrymple_2D -- the interaction of one visited pair (i, j)
c     with dynamic (Dalrymple) boundaries, where boundary particles are
c     treated exactly like fluid.  Called by celij_BC_Dalrymple_2D and
c     self_BC_Dalrymple_2D once the pair passed the distance test.
c     Spec algorithm.md 5.4 and 17.5 steps 3-15 (Dalrymple branch).
c     In: indices, separation (drx, drz) = x_i - x_j (XZ kind), rr2.
      subroutine pair_Dalrymple_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real dux, dwz, frx, frz, Wab, rhobar, robar, cbar, dot
      real pmp, fw, ri, rj, termi, termj, eni, enj, dvgw, fxi, fxj
      real gx, gz, vki, vkj, frxj, frzj, dvgwj

      dux = up(i) - up(j)
      dwz = wp(i) - wp(j)
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
c     kernel corrections (riemann-and-corrections.md 2, 3.2): (frx,
c     frz) becomes G_i and (frxj, frzj) G_j
      frxj = frx
      frzj = frz
      if (i_kernelcorrection .eq. 1) then
         call kernel_correction_KC_2D(i, j, Wab)
      else if (i_kernelcorrection .eq. 2) then
         call kernel_correction_KGC_2D(i, j, frx, frz, frxj, frzj)
      endif

      rhobar = 0.5*(rhop(i) + rhop(j))
      robar  = 2./(rhop(i) + rhop(j))
      cbar   = 0.5*(cs(i) + cs(j))
      dot    = drx*dux + drz*dwz
      visc_dt = max(dot/(rr2 + eta2), visc_dt)

      pmp = pr(i) + pr(j)
      if (i_tensile .eq. 1) then
         fw = Wab*od_Wdeltap
         fw = fw*fw
         fw = fw*fw
         if (p(i) .gt. 0.) then
            ri = 0.01*pr(i)
         else
            ri = 0.2*abs(pr(i))
         endif
         if (p(j) .gt. 0.) then
            rj = 0.01*pr(j)
         else
            rj = 0.2*abs(pr(j))
         endif
         pmp = pmp + (ri + rj)*fw
      endif

c     pressure
      ax(i) = ax(i) - pm(j)*pmp*frx
      az(i) = az(i) - pm(j)*pmp*frz
      ax(j) = ax(j) + pm(i)*pmp*frxj
      az(j) = az(j) + pm(i)*pmp*frzj

c     velocity-gradient sums (needed by the SPS model only)
      if (i_viscos .eq. 3) then
         gx = pVol(j)*frx
         gz = pVol(j)*frz
         dudx(i) = dudx(i) - dux*gx
         dudz(i) = dudz(i) - dux*gz
         dwdx(i) = dwdx(i) - dwz*gx
         dwdz(i) = dwdz(i) - dwz*gz
         gx = pVol(i)*frxj
         gz = pVol(i)*frzj
         dudx(j) = dudx(j) - dux*gx
         dudz(j) = dudz(j) - dux*gz
         dwdx(j) = dwdx(j) - dwz*gx
         dwdz(j) = dwdz(j) - dwz*gz
      endif

c     viscosity (adds its own terms to ax, az)
      if (i_visc_phases .eq. 1) call pair_viscosity_2D(i, j)
      call viscosity_2D(i, j, drx, drz, rr2, dux, dwz, frx, frz, frxj,
     &     frzj, dot,
     &     rhobar, robar, cbar, termi, termj)

c     thermal energy
      eni = 0.5*pmp*(frx*dux + frz*dwz)
      enj = 0.5*pmp*(frxj*dux + frzj*dwz)
      aTE(i) = aTE(i) + pm(j)*(eni + termi)
      aTE(j) = aTE(j) + pm(i)*(enj + termj)

c     continuity
      dvgw = dux*frx + dwz*frz
      dvgwj = dux*frxj + dwz*frzj
      ar(i) = ar(i) + pm(j)*dvgw
      ar(j) = ar(j) + pm(i)*dvgwj

c     XSPH
      fxi = pm(j)*Wab*robar
      xcor(i) = xcor(i) - dux*fxi
      zcor(i) = zcor(i) - dwz*fxi
      fxj = pm(i)*Wab*robar
      xcor(j) = xcor(j) + dux*fxj
      zcor(j) = zcor(j) + dwz*fxj

c     vorticity, on snapshot steps, fluid pairs only
      if (iSnapshot .eq. 1 .and. i_vort .eq. 1 .and.
     &     i .gt. nb .and. j .gt. nb) then
         vki = pm(j)/rhop(i)
         vort_a(i) = vort_a(i) + dwz*frx*vki
         vort_b(i) = vort_b(i) + dux*frz*vki
         vkj = pm(i)/rhop(j)
         vort_a(j) = vort_a(j) + dwz*frxj*vkj
         vort_b(j) = vort_b(j) + dux*frzj*vkj
      endif
      end
