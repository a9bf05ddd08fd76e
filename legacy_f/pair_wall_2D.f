c     pair_wall_2D -- one boundary-fluid pair of the Adami wall pass
c     (wall_treatment adami or morris, docs/microsph.md "Wall
c     treatment"; Adami, Hu & Adams 2012, Eqs. 22 and 27): the Shepard
c     sums of the boundary particle b over its fluid neighbours f, W,
c     d_f W, u_f W, w_f W, p_f W and rho_f (x_b - x_f) W; fluid pairs
c     add nothing.  Twin of src_c/pair_wall_2d.h.
      subroutine pair_wall_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab

      if ((i .le. nb) .eqv. (j .le. nb)) return
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      if (i_wall_stage .eq. 2) then
         if (i .le. nb) then
            call wall_fix_2D(i, j, -frx, -frz, Wab)
         else
            call wall_fix_2D(j, i, frx, frz, Wab)
         endif
         return
      endif
      if (i .le. nb) then
         call wall_add_2D(i, j, real(drx), real(drz), Wab)
      else
         call wall_add_2D(j, i, real(-drx), real(-drz), Wab)
      endif
      end

c     wall_add_2D -- the sums of boundary particle ib from fluid
c     particle jf at separation (rx, rz) = x_ib - x_jf, kernel value w
      subroutine wall_add_2D(ib, jf, rx, rz, w)
      include 'common.2D'
      integer ib, jf
      real rx, rz, w
      real rw

      rw = rhop(jf)*w
      wall_sw(ib) = wall_sw(ib) + w
      wall_sd(ib) = wall_sd(ib) + wall_d(jf)*w
      wall_su(ib) = wall_su(ib) + up(jf)*w
      wall_sv(ib) = wall_sv(ib) + wp(jf)*w
      wall_sp(ib) = wall_sp(ib) + p(jf)*w
      wall_sx(ib) = wall_sx(ib) + rx*rw
      wall_sz(ib) = wall_sz(ib) + rz*rw
      end

c     wall_fix_2D -- stage 2 (wall_restore): fluid particle jf's density
c     rate and XSPH velocity back to the prescribed velocity of wall
c     particle ib, D = v_ib(extrapolated) - v_ib(prescribed):
c     rdot += m_ib D.grad W, ux -= eps m_ib D W 2/(rho_jf + rho_ib);
c     (gx, gz) = grad_jf W
      subroutine wall_fix_2D(ib, jf, gx, gz, w)
      include 'common.2D'
      integer ib, jf
      real gx, gz, w
      real ddx, ddz, fx

      ddx = up(ib) - wall_u0(ib)
      ddz = wp(ib) - wall_w0(ib)
      rdot(jf) = rdot(jf) + pm(ib)*(ddx*gx + ddz*gz)
      fx = eps*(pm(ib)*w*(2./(rhop(jf) + rhop(ib))))
      ux(jf) = ux(jf) - ddx*fx
      wx(jf) = wx(jf) - ddz*fx
      end
