c     color_cal_selfij -- same-cell visit of cell j1 of the colour pass:
c     fluid pairs (thesis Appendix A; spec microsph.md 2).
      subroutine color_cal_selfij(j1)
      include 'common.2D'
      integer j1

      call msph_self_2D(5, j1, 2)
      end
