c     pair_Monaghan_FloatingBodies_2D -- the interaction of one visited
c     pair (i, j) with repulsive (Monaghan) boundaries in a run with
c     floating bodies.  Fluid pairs as pair_Monaghan_2D with the
c     legacy slips (XSPH of j with m_j in neighbour visits, energy of
c     i with T_j in self visits); fluid-boundary pairs: the body-aware
c     wall force and the wall viscosity on the fluid particle, and
c     their reaction times the fluid mass on a body particle;
c     boundary-boundary pairs: the contact force (times the partner's
c     mass) of a body particle with a wall or a particle of another
c     body.  iself = 1 in a self visit, 0 in a neighbour visit.
c     Called by celij/self_BC_Monaghan_FloatingBodies_2D once the pair
c     passed the distance test.  Spec floating-bodies.md 3.3;
c     algorithm.md 17.5 steps 1-8.
      subroutine pair_Monaghan_FloatingBodies_2D(i, j, drx, drz, rr2,
     &     iself)
      include 'common.2D'
      integer i, j, iself
      real(kind_p) drx, drz, mdrx, mdrz
      real rr2
      real dux, dwz, frx, frz, Wab, rhobar, robar, cbar, dot
      real pmp, fw, ri, rj, termi, termj, eni, enj, dvgw, fxi, fxj
      real gx, gz, vki, vkj, frxj, frzj, dvgwj, fxbp, fzbp, tau_w, vv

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

      if (i .gt. nb .and. j .gt. nb) then
c        ---- fluid - fluid ----
         ax(i) = ax(i) - pm(j)*pmp*frx
         az(i) = az(i) - pm(j)*pmp*frz
         ax(j) = ax(j) + pm(i)*pmp*frxj
         az(j) = az(j) + pm(i)*pmp*frzj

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

         if (i_visc_phases .eq. 1) call pair_viscosity_2D(i, j)
         call viscosity_2D(i, j, drx, drz, rr2, dux, dwz, frx, frz,
     &        frxj, frzj, dot, rhobar, robar, cbar, termi, termj)

         dvgw = dux*frx + dwz*frz
         dvgwj = dux*frxj + dwz*frzj
         ar(i) = ar(i) + pm(j)*dvgw
         ar(j) = ar(j) + pm(i)*dvgwj

         eni = 0.5*pmp*(frx*dux + frz*dwz)
         enj = 0.5*pmp*(frxj*dux + frzj*dwz)
         if (iself .eq. 1) then
c           legacy slip: T_j in the energy of i
            aTE(i) = aTE(i) + pm(j)*(eni + termj)
         else
            aTE(i) = aTE(i) + pm(j)*(eni + termi)
         endif
         aTE(j) = aTE(j) + pm(i)*(enj + termj)

         fxi = pm(j)*Wab*robar
         xcor(i) = xcor(i) - dux*fxi
         zcor(i) = zcor(i) - dwz*fxi
         if (iself .eq. 1) then
            fxj = pm(i)*Wab*robar
         else
c           legacy slip: m_j in the XSPH of j
            fxj = pm(j)*Wab*robar
         endif
         xcor(j) = xcor(j) + dux*fxj
         zcor(j) = zcor(j) + dwz*fxj

         if (iSnapshot .eq. 1 .and. i_vort .eq. 1) then
            vki = pm(j)/rhop(i)
            vort_a(i) = vort_a(i) + dwz*frx*vki
            vort_b(i) = vort_b(i) + dux*frz*vki
            vkj = pm(i)/rhop(j)
            vort_a(j) = vort_a(j) + dwz*frxj*vkj
            vort_b(j) = vort_b(j) + dux*frzj*vkj
         endif

      else if (i .gt. nb) then
c        ---- fluid i, boundary j ----
         call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &        fxbp, fzbp)
         ax(i) = ax(i) + fxbp
         az(i) = az(i) + fzbp
         tau_w = pVol(i)*visc_wall*((drx*frx + drz*frz)/(rr2 + eta2))
         ax(i) = ax(i) + tau_w*dux
         az(i) = az(i) + tau_w*dwz
         if (j .gt. nbfm) then
            ax(j) = ax(j) - fxbp*pm(i)
            az(j) = az(j) - fzbp*pm(i)
            if (iself .eq. 1) then
               vv = pVol(j)
            else
               vv = pVol(i)
            endif
            tau_w = vv*visc_wall*((drx*frx + drz*frz)/(rr2 + eta2))
            ax(j) = ax(j) - tau_w*dux*pm(i)
            az(j) = az(j) - tau_w*dwz*pm(i)
         endif

      else if (j .gt. nb) then
c        ---- boundary i, fluid j ----
         mdrx = -drx
         mdrz = -drz
         call monaghanBC_FloatingBodies_2D(j, i, mdrx, mdrz, -dux,
     &        -dwz, fxbp, fzbp)
         ax(j) = ax(j) + fxbp
         az(j) = az(j) + fzbp
         tau_w = pVol(j)*visc_wall*((drx*frxj + drz*frzj)/(rr2 + eta2))
         ax(j) = ax(j) - tau_w*dux
         az(j) = az(j) - tau_w*dwz
         if (i .gt. nbfm) then
            ax(i) = ax(i) - fxbp*pm(j)
            az(i) = az(i) - fzbp*pm(j)
            tau_w = pVol(i)*visc_wall*((drx*frx + drz*frz)
     &           /(rr2 + eta2))
            ax(i) = ax(i) + tau_w*dux*pm(j)
            az(i) = az(i) + tau_w*dwz*pm(j)
         endif

      else if (i .gt. nbfm .and. j .gt. nbfm) then
c        ---- two body particles: contact of different bodies ----
         if (num_FB .gt. 1 .and. ibody(i) .ne. ibody(j)) then
            call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &           fxbp, fzbp)
            ax(i) = ax(i) + fxbp*pm(j)
            az(i) = az(i) + fzbp*pm(j)
            ax(j) = ax(j) - fxbp*pm(j)
            az(j) = az(j) - fzbp*pm(j)
         endif

      else if (i .gt. nbfm) then
c        ---- body particle i, wall j ----
         call monaghanBC_FloatingBodies_2D(i, j, drx, drz, dux, dwz,
     &        fxbp, fzbp)
         ax(i) = ax(i) + fxbp*pm(j)
         az(i) = az(i) + fzbp*pm(j)

      else if (j .gt. nbfm) then
c        ---- wall i, body particle j ----
         mdrx = -drx
         mdrz = -drz
         call monaghanBC_FloatingBodies_2D(j, i, mdrx, mdrz, -dux,
     &        -dwz, fxbp, fzbp)
         ax(j) = ax(j) + fxbp*pm(i)
         az(j) = az(j) + fzbp*pm(i)
      endif
      end
