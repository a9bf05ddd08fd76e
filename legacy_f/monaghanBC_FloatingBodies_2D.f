c     monaghanBC_FloatingBodies_2D -- the body-aware repulsive force B
c     exerted by boundary particle ib on particle ia, a fluid particle
c     (per unit mass, with the lattice factor m_f) or, in a contact, a
c     body particle (strength from c0, either side of ib, with the
c     Coulomb friction along ib's tangent, whose sums go to the
c     friction sums and contact counts of the bodies of ia and ib).
c     In: separation (drx, drz) = x_a - x_b (XZ kind), velocity
c     difference (dux, dwz) = v_a - v_b.  Out: (fxbp, fzbp), zero when
c     ia is outside ib's band.  Spec floating-bodies.md 4.
      subroutine monaghanBC_FloatingBodies_2D(ia, ib, drx, drz, dux,
     &     dwz, fxbp, fzbp)
      include 'common.2D'
      integer ia, ib
      real(kind_p) drx, drz
      real dux, dwz, fxbp, fzbp
      real psi, dxpar, dzpar, xi, delta, qq, un, aa_r, eps_z, dh
      real eps_v, aap, qf, fb, cc, fmax, prx, chi, tab, amu, fF
      real upar, sgn, Fs, FD, rpar, FSD, phi, Fxf, Fzf
      integer k, kb
      logical body_a

      fxbp = 0.
      fzbp = 0.
      body_a = ia .le. nb
      psi   = drx*xnb(ib) + drz*znb(ib)
      dxpar = drx - psi*xnb(ib)
      dzpar = drz - psi*znb(ib)
      xi    = dxpar*tnx(ib) + dzpar*tnz(ib)
      if (xi .gt. 0.) then
         delta = deltap_fwd(ib)
      else
         delta = deltap_back(ib)
      endif
      if (psi .gt. 0.) then
         qq = psi*one_over_2h
      else if (psi .lt. 0.) then
         qq = 0.2*abs(psi)*one_over_2h
      else
         qq = h*0.001*one_over_2h
      endif
      prx = abs(xi)/delta

      if (.not. (qq .lt. 1. .and. abs(xi) .lt. delta .and.
     &    (psi .gt. 0. .or. body_a))) return

      un = dux*xnb(ib) + dwz*znb(ib)
      if (.not. body_a) then
         if (un .gt. 0.) then
            aa_r = (0.01*cs(ia)*cs(ia)*ovbeta2 - cs(ia)*un*ovbeta)
     &           *one_over_h
         else
            aa_r = 0.01*(cs(ia)*cs(ia)*ovbeta2)*one_over_h
         endif
      else
         cc = cs0
         if (un .gt. 0.) then
            aa_r = (0.01*(0.5*abs(cc*cc))*ovbeta2 - cc*un*ovbeta)
     &           *one_over_h
         else
            aa_r = (0.01*0.*ovbeta2 - 10.*cc*un*ovbeta)*one_over_h
         endif
         if (qq .lt. 0.2) then
            qq = h*0.001*one_over_2h
            qq = qq*qq
         endif
      endif
      eps_z = abs(1. - zp(ib)/h_SWL)
      dh = (up(ib)*up(ib) + wp(ib)*wp(ib))/(2.*abs(grz)*h_SWL)
      if (body_a) then
         eps_z = 1. + dh
      else if (eps_z .gt. (1. - 0.02)) then
         eps_z = 1.
      else if (zp(ia) .gt. h_SWL) then
         eps_z = 0.02 + dh
      else
         eps_z = 0.02 + eps_z + dh
      endif
      if (un .gt. 0.) then
         eps_v = 0.
      else
         eps_v = 40.*abs(un)/cs0
      endif
      if (eps_v .gt. 1.) eps_v = 1.
      aap = aa_r*(eps_z + eps_v)
      qf  = (1. - qq)/sqrt(qq)
      fb  = 0.5*(1. + cos(pi*abs(xi)/delta))*(aap*qf)*vnorm_mass
      fxbp = xnb(ib)*fb
      fzbp = znb(ib)*fb
      if (.not. body_a) return

c     ---- friction of a body particle (4.4) ----
      fmax = aap*qf*vnorm_mass
      chi = 1. - prx
      tab = abs(tnx(ia)*tnx(ib) + tnz(ia)*tnz(ib))
      k = ibody(ia)
      amu = FB_mu(k)
      if (tab .lt. 0.6) then
         amu = 0.
         fxbp = 0.
         fzbp = 0.
         fF = 0.
      else
         fF = fmax
      endif
      upar = dux*tnx(ib) + dwz*tnz(ib)
      if (upar .gt. 0.) then
         sgn = 1.
      else if (upar .lt. 0.) then
         sgn = -1.
      else
         sgn = 0.
      endif
      Fs = abs(FB_XnF(k)*tnx(ib) + FB_ZnF(k)*tnz(ib))
      FD = amu*fF*pm(ia)
      rpar = abs(upar)*oupar_max
      if (rpar .lt. 1.) then
         phi = -(sgn*chi*min(FD, Fs))
      else if (rpar .lt. 2.) then
         FSD = Fs + (FD - Fs)*(rpar - 1.)
         phi = -(sgn*chi*min(FD, FSD))
      else
         phi = -(sgn*chi*FD)
      endif
      Fxf = phi*tnx(ib)
      Fzf = phi*tnz(ib)
      FB_Xfric(k) = FB_Xfric(k) + Fxf
      FB_Zfric(k) = FB_Zfric(k) + Fzf
      fxbp = fxbp + Fxf/pm(ia)
      fzbp = fzbp + Fzf/pm(ia)
      if (chi .gt. 0.5 .and. tab .gt. 0.6) n_fric(k) = n_fric(k) + 1
      if (ib .gt. nbfm) then
         kb = ibody(ib)
         FB_Xfric(kb) = FB_Xfric(kb) - Fxf
         FB_Zfric(kb) = FB_Zfric(kb) - Fzf
         if (chi .gt. 0.5 .and. tab .gt. 0.6)
     &        n_fric(kb) = n_fric(kb) + 1
      endif
      end
