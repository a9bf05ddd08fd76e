c     correct_2D -- after a force evaluation: gravity for fluid
c     particles still in the domain (and the Micro-SPH body force), the
c     XSPH-corrected advection velocity, and (SPS model only) the
c     sub-particle-scale stress divided by rho for the next force
c     evaluation.  Spec algorithm.md 6, 17.10; microsph.md 4.
      subroutine correct_2D
      include 'common.2D'
      integer i
      real fl, prod, visc_t, div, sps_k, sps_b, ovrho

      do i = nb + 1, np
         fl = real(iflag(i))
         udot(i) = udot(i) + grx*fl
         wdot(i) = wdot(i) + grz*fl
         xdot(i) = up(i) + ux(i)
         zdot(i) = wp(i) + wx(i)
      enddo
      if (i_microsph .eq. 1) then
c        the Micro-SPH body force per unit mass (microsph.md 4)
         do i = nb + 1, np
            fl = real(iflag(i))
            udot(i) = udot(i) + body_fx*fl
            wdot(i) = wdot(i) + body_fz*fl
         enddo
      endif

      if (i_viscos .eq. 3) then
         do i = nb + 1, np
            prod = 2.*(dudx(i)*dudx(i) + dwdz(i)*dwdz(i))
     &           + (dudz(i) + dwdx(i))*(dudz(i) + dwdx(i))
            visc_t = Smag*sqrt(prod)
            div = dudx(i) + dwdz(i)
            sps_k = (2./3.)*visc_t*div
            sps_b = Blin*prod
            ovrho = 1./rhop(i)
            tau_xx(i) = (2.*visc_t*dudx(i) - sps_k - sps_b)*ovrho
            tau_xz(i) = visc_t*(dudz(i) + dwdx(i))*ovrho
            tau_zz(i) = (2.*visc_t*dwdz(i) - sps_k - sps_b)*ovrho
         enddo
      endif
      end
