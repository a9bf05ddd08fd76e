      logical function fill_exclude_2D(x, z)
c     ------------------------------------------------------------------
c     Object exclusion of an SC fill candidate (spec particle-
c     generation.md 5, moving-boundaries.md 8.3, 8.5); .true. drops
c     the candidate and its BCC companion.
c       * BEACH with a wavemaker: drop if x <= X_paddle(z) + dx/2 of
c         the last wavemaker entered (a BOX makes no paddle test);
c       * sliding wedge: drop if x1 - dx/4 <= x <= x2 + dx/4 and
c         z <= z_top + dz/2 (the single helpers of wedge_2D);
c       * floating bodies, in the body frame (rotated back by the body
c         angle): square, about its centre: drop if |x'| < X/2 +
c         0.99 dx and |z'| < Z/2 + 0.99 dz; Antifer, about the snapped
c         bottom-left corner: drop if -0.99 dx < x' < bottom + 0.99 dx
c         and -0.99 dz < z' < height + 0.99 dz (the snapped box: no
c         sloping-side test is seen in G17, G19, docs/fidelity.md);
c       * when the last obstacle entered was a trapezoid: the
c         trapezoids in entry order, the first one rejecting wins.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision x, z, paddle_x_2D
      external paddle_x_2D
      integer t
      real zf
      double precision xb, zb

      fill_exclude_2D = .false.
      if (i_geometry .eq. 2 .and. iopt_wm1 .eq. 1 .and. nwm .gt. 0)
     &     then
         if (.not. (x .gt. paddle_x_2D(nwm, z) + dx/2.)) then
            fill_exclude_2D = .true.
            return
         endif
      endif
      if (iopt_RaichlenWedge .eq. 1) then
         if (x .ge. wd_x1 - dx/4. .and. x .le. wd_x2 + dx/4. .and.
     &       z .le. wd_zt + dz/2.) then
            fill_exclude_2D = .true.
            return
         endif
      endif
      do t = 1, nfb
         if (fb_type(t) .eq. 1) then
            xb = (x - fb_xc(t))*fb_ct(t) + (z - fb_zc(t))*fb_st(t)
            zb = -(x - fb_xc(t))*fb_st(t) + (z - fb_zc(t))*fb_ct(t)
            if (abs(xb) .lt. 0.5*fb_X(t) + 0.99*dx .and.
     &          abs(zb) .lt. 0.5*fb_Z(t) + 0.99*dz) then
               fill_exclude_2D = .true.
               return
            endif
         else
            xb = (x - fb_x0(t))*fb_ct(t) + (z - fb_z0(t))*fb_st(t)
            zb = -(x - fb_x0(t))*fb_st(t) + (z - fb_z0(t))*fb_ct(t)
            if (xb .gt. -0.99*dx .and. xb .lt. fb_bot(t) + 0.99*dx
     &          .and. zb .gt. -0.99*dz .and.
     &          zb .lt. fb_hgt(t) + 0.99*dz) then
               fill_exclude_2D = .true.
               return
            endif
         endif
      end do
      if (i_lasttrap .ne. 1) return
      do t = 1, ntrap
         if (x .ge. tr_x(4,t)) then
            continue
         else if (x .ge. tr_x(3,t)) then
            zf = real(tr_z(3,t) + (x - tr_x(3,t))*tr_s3(t), 4)
            if (z .lt. zf + (0.75+0.5)*dz) then
               fill_exclude_2D = .true.
               return
            endif
         else if (x .ge. tr_x(2,t)) then
            zf = real((int(tr_z(2,t)/dz) + 1)*dz, 4)
            if (z .lt. zf + 0.75*dz) then
               fill_exclude_2D = .true.
               return
            endif
         else if (x .ge. tr_x(1,t)) then
            zf = real(tr_z(1,t) + (x - tr_x(1,t))*tr_s1(t), 4)
            if (z .lt. zf + 0.75*dz) then
               fill_exclude_2D = .true.
               return
            endif
         endif
      end do
      end
