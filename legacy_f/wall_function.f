c     wall_function -- wall_treatment adami or morris (docs/microsph.md
c     "Wall treatment"; Adami, Hu & Adams 2012; Morris, Fox & Zhu
c     1997): the distance d of every particle to the wall surfaces
c     (wall_distance_2D), one pass over the boundary-fluid pairs
c     (cell_pairs_2D(10), pair_wall_2D), then for each boundary
c     particle b the Shepard-averaged fluid velocity v~ (Eq. 22), the
c     velocity the force pass sees (adami: 2 v_prescribed - v~, Eq. 23;
c     morris: v_prescribed - (d_b/d~)(v~ - v_prescribed), the ratio at
c     most 8), the pressure p_b = (sum p_f W + g.sum rho_f r_bf W)/
c     sum W (Eq. 27, a_w = 0) and the density from the inverted Tait
c     EoS (Eq. 28), then p and c from the EoS.  Twin of
c     src_c/wall_function.c, the same arithmetic in the same order.
      subroutine wall_function
      include 'common.2D'
      real ratio_min, ratio_max
      parameter (ratio_min = 1.0e-3, ratio_max = 8.0)
      integer i, ib
      real gx, gz, ogam, u0, w0, sw, ut, wt, pw, ex, dav, ratio, rho
      real wall_distance_2D

      if (i_wall .lt. 1) return
      do i = 1, np
         wall_d(i) = wall_distance_2D(i)
      enddo
      do ib = 1, nb
         wall_sd(ib) = 0.
         wall_sw(ib) = 0.
         wall_su(ib) = 0.
         wall_sv(ib) = 0.
         wall_sp(ib) = 0.
         wall_sx(ib) = 0.
         wall_sz(ib) = 0.
      enddo
      i_wall_stage = 1
      call cell_pairs_2D(10)
      gx = grx + body_fx
      gz = grz + body_fz
      ogam = 1./real(i_gamma)
      do ib = 1, nb
         u0 = up(ib)
         w0 = wp(ib)
         sw = wall_sw(ib)
         ut = u0
         wt = w0
         pw = 0.
         wall_u0(ib) = u0
         wall_w0(ib) = w0
         if (sw .gt. 0.) then
            ut = wall_su(ib)/sw
            wt = wall_sv(ib)/sw
            pw = (wall_sp(ib) + (gx*wall_sx(ib) + gz*wall_sz(ib)))/sw
         endif
         ex = 1.
         if (i_wall .eq. 2) then
            dav = 0.
            if (sw .gt. 0.) dav = wall_sd(ib)/sw
            ex = 0.
            if (dav .gt. 0.) ex = wall_d(ib)/dav
            if (ex .gt. ratio_max) ex = ratio_max
         endif
         up(ib) = u0 - ex*(ut - u0)
         wp(ib) = w0 - ex*(wt - w0)
         ratio = pw/B + 1.
         if (ratio .lt. ratio_min) ratio = ratio_min
         rho = rho0*ratio**ogam
         rhop(ib) = rho
         rhoo(ib) = rho
         pVol(ib) = pm(ib)/rho
         call EoS_Tait_2D(rho, p(ib), cs(ib))
      enddo
      end

c     wall_distance_2D -- distance of particle i to the wall surfaces:
c     a fluid particle's to the nearest surface (0 when outside), a
c     boundary particle's depth into its wall (a cylinder's R - r,
c     else the distance outside the box 0..wall_xw, 0..wall_zw)
      real function wall_distance_2D(i)
      include 'common.2D'
      real cyl_tol
      parameter (cyl_tol = 1.0e-4)
      integer i, k
      real x, z, d, ddx, ddz, dc, ox, oz
      logical per, top, bnd

      x = real(xp(i))
      z = real(zp(i))
      per = i_periodicOBs(1) .eq. 1
      top = i_wall_top .eq. 1
      bnd = i .le. nb
      d = z
      if (top) d = min(d, wall_zw - z)
      if (.not. per) d = min(d, min(x, wall_xw - x))
      do k = 1, n_wall_cyl
         ddx = x - wall_cx(k)
         ddz = z - wall_cz(k)
         dc = sqrt(ddx*ddx + ddz*ddz) - wall_cr(k)
         if (bnd .and. dc .lt. cyl_tol*wall_cr(k)) then
            wall_distance_2D = max(-dc, 0.)
            return
         endif
         d = min(d, dc)
      enddo
      if (.not. bnd) then
         wall_distance_2D = max(d, 0.)
         return
      endif
      ox = 0.
      if (.not. per) ox = max(max(-x, x - wall_xw), 0.)
      oz = max(-z, 0.)
      if (top) oz = max(oz, z - wall_zw)
      wall_distance_2D = sqrt(ox*ox + oz*oz)
      end
