      subroutine pair_Monaghan_RiemannConservative_2D(i, j, drx,
     &     drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      call error_2D('x', 0, 'x', 'stub')
      end
