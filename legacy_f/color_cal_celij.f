c     color_cal_celij -- neighbour-cell visit (j1, j2) of the colour
c     pass: fluid particles of j1 against fluid particles of j2 (thesis
c     Appendix A; spec microsph.md 2).
      subroutine color_cal_celij(j1, j2, lx2)
      include 'common.2D'
      integer j1, j2, lx2

      call msph_celij_2D(5, j1, j2, 2, 2, lx2)
      end
