c     riemann_keep_sums_2D -- for particle i at the start of a force
c     evaluation: the gradient sums of the previous evaluation become
c     the MUSCL slopes (*_o) and the sums are zeroed (those of u, w are
c     zeroed by the caller).  Spec riemann-and-corrections.md 5.1, 7.2;
c     algorithm.md 17.4.
      subroutine riemann_keep_sums_2D(i)
      include 'common.2D'
      integer i

      dudx_o(i) = dudx(i)
      dudz_o(i) = dudz(i)
      dwdx_o(i) = dwdx(i)
      dwdz_o(i) = dwdz(i)
      drhodx_o(i) = drhodx(i)
      drhodz_o(i) = drhodz(i)
      dTEdx_o(i) = dTEdx(i)
      dTEdz_o(i) = dTEdz(i)
      drudx_o(i) = drudx(i)
      drudz_o(i) = drudz(i)
      drwdx_o(i) = drwdx(i)
      drwdz_o(i) = drwdz(i)
      dEdx_o(i) = dEdx(i)
      dEdz_o(i) = dEdz(i)
      drhodx(i) = 0.
      drhodz(i) = 0.
      dTEdx(i) = 0.
      dTEdz(i) = 0.
      drudx(i) = 0.
      drudz(i) = 0.
      drwdx(i) = 0.
      drwdz(i) = 0.
      dEdx(i) = 0.
      dEdz(i) = 0.
      end
