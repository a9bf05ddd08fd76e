c     monaghanBC_2D -- repulsive force of Monaghan and Kos exerted by
c     boundary particle ib on fluid particle ia (per unit mass).
c     In: separation (drx, drz) = x_a - x_b (XZ kind) and velocity
c     difference (dux, dwz) = v_a - v_b.  Out: (fxbp, fzbp), zero when
c     the particle is outside the boundary particle's band.
c     Spec algorithm.md 7.2 and 17.8.
      subroutine monaghanBC_2D(ia, ib, drx, drz, dux, dwz, fxbp, fzbp)
      include 'common.2D'
      integer ia, ib
      real(kind_p) drx, drz
      real dux, dwz, fxbp, fzbp
      real psi, dxpar, dzpar, xi, delta, qq, un, aa_r, eps_z, dh
      real eps_v, aap, fb

      fxbp = 0.
      fzbp = 0.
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

      if (qq .lt. 1. .and. psi .gt. 0. .and. abs(xi) .lt. delta) then
         un = dux*xnb(ib) + dwz*znb(ib)
         if (un .gt. 0.) then
            aa_r = (0.01*cs(ia)*cs(ia)*ovbeta2 - cs(ia)*un*ovbeta)
     &           *one_over_h
         else
            aa_r = 0.01*(cs(ia)*cs(ia)*ovbeta2)*one_over_h
         endif
         eps_z = abs(1. - zp(ib)/h_SWL)
         dh = (up(ib)*up(ib) + wp(ib)*wp(ib))/(2.*abs(grz)*h_SWL)
         if (eps_z .gt. (1. - 0.02)) then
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
         fb  = 0.5*(1. + cos(pi*abs(xi)/delta))*(aap*(1. - qq)/sqrt(qq))
         fxbp = xnb(ib)*fb
         fzbp = znb(ib)*fb
      endif
      end
