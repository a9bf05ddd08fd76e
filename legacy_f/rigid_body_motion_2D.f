c     rigid_body_motion_2D -- the rigid-body update of every floating
c     body over the half step ht_FB: force and torque sums of its
c     particles' pair sums plus gravity, the non-friction force per
c     contact X_nF, Z_nF, the centre moved with the old centre
c     velocity, U, W, Omega advanced, the particles moved with their own
c     velocities, new offsets (x-periodic runs: wrapped centre and
c     offsets) and velocities U + Omega xi_z, W - Omega xi_x (Omega
c     clockwise).  With repulsive boundaries the normals of the body
c     particles are then recomputed.
c     Spec floating-bodies.md 5.
      subroutine rigid_body_motion_2D
      include 'common.2D'
      integer k, i
      real(kind_p) Xc_old, Zc_old
      real U_old, W_old, Om_old, T, Ubdot, Wbdot, Ombdot, xh

      xh = 0.5*vlx
      do k = 1, num_FB
         U_old = FB_U(k)
         W_old = FB_W(k)
         Xc_old = FB_Xc(k)
         Zc_old = FB_Zc(k)
         Om_old = FB_Omega(k)
         T = 0.
         do i = nb_FB(k - 1) + 1, nb_FB(k)
            FB_Fx(k) = FB_Fx(k) + ax(i)
            FB_Fz(k) = FB_Fz(k) + az(i)
            T = T + (FB_zi(i)*ax(i) - FB_xi(i)*az(i))
         enddo
         FB_Fx(k) = FB_Fx(k) + FB_M(k)*grx
         FB_Fz(k) = FB_Fz(k) + FB_M(k)*grz
         if (n_fric(k) .gt. 0) then
            FB_XnF(k) = (FB_Fx(k) - FB_Xfric(k))/real(n_fric(k))
            FB_ZnF(k) = (FB_Fz(k) - FB_Zfric(k))/real(n_fric(k))
         else
            FB_XnF(k) = (FB_Fx(k) + FB_M(k)*grx) - FB_Xfric(k)
            FB_ZnF(k) = (FB_Fz(k) + FB_M(k)*grz) - FB_Zfric(k)
         endif
         Ubdot = FB_Fx(k)/FB_M(k)
         Wbdot = FB_Fz(k)/FB_M(k)
         Ombdot = T/FB_I(k)
         FB_Xc(k) = Xc_old + ht_FB*U_old
         FB_Zc(k) = Zc_old + ht_FB*W_old
         FB_U(k) = U_old + ht_FB*Ubdot
         FB_W(k) = W_old + ht_FB*Wbdot
         FB_Omega(k) = Om_old + ht_FB*Ombdot
         if (i_periodicOBs(1) .eq. 1) then
            if (FB_Xc(k) .gt. xmax_container) then
               FB_Xc(k) = real((FB_Xc(k) - xmax_container_double)
     &              + xmin_container_double)
            else if (FB_Xc(k) .lt. xmin_container) then
               FB_Xc(k) = real(xmax_container_double
     &              - (xmin_container_double - FB_Xc(k)))
            endif
         endif
         do i = nb_FB(k - 1) + 1, nb_FB(k)
            xp(i) = xp(i) + ht_FB*up(i)
            zp(i) = zp(i) + ht_FB*wp(i)
            FB_xi(i) = xp(i) - FB_Xc(k)
            FB_zi(i) = zp(i) - FB_Zc(k)
            if (i_periodicOBs(1) .eq. 1) then
               if (FB_xi(i) .gt. xh) FB_xi(i) =
     &              -real((xmax_container_double - xp(i))
     &              + (FB_Xc(k) - xmin_container_double))
               if (-FB_xi(i) .gt. xh) FB_xi(i) =
     &              real((xp(i) - xmin_container_double)
     &              + (xmax_container_double - FB_Xc(k)))
            endif
            up(i) = FB_U(k) + FB_Omega(k)*FB_zi(i)
            wp(i) = FB_W(k) - FB_Omega(k)*FB_xi(i)
         enddo
      enddo
      if (IBC .eq. 1) call updateNormals_2D(nbfm + 1, nb)
      end
