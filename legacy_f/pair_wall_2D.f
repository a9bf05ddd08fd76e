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
      if (i .le. nb) then
         call wall_add_2D(i, j, real(drx), real(drz), Wab)
      else
         call wall_add_2D(j, i, real(-drx), real(-drz), Wab)
      endif
      end

c     wall_add_2D -- the sums of boundary particle b from fluid
c     particle f at separation (rx, rz) = x_b - x_f, kernel value w
      subroutine wall_add_2D(b, f, rx, rz, w)
      include 'common.2D'
      integer b, f
      real rx, rz, w
      real rw

      rw = rhop(f)*w
      wall_sw(b) = wall_sw(b) + w
      wall_sd(b) = wall_sd(b) + wall_d(f)*w
      wall_su(b) = wall_su(b) + up(f)*w
      wall_sv(b) = wall_sv(b) + wp(f)*w
      wall_sp(b) = wall_sp(b) + p(f)*w
      wall_sx(b) = wall_sx(b) + rx*rw
      wall_sz(b) = wall_sz(b) + rz*rw
      end
