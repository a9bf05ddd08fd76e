c     wall_cal_celij -- neighbour-cell visit (j1, j2) of the Adami wall
c     pass: particles of kind kind_p1 in j1 against kinds
c     ini_kind_p2..2 in j2, as in the force evaluation
c     (docs/microsph.md "Wall treatment").
      subroutine wall_cal_celij(j1, j2, kind_p1, ini_kind_p2, lx2)
      include 'common.2D'
      integer j1, j2, kind_p1, ini_kind_p2, lx2

      call msph_celij_2D(10, j1, j2, kind_p1, ini_kind_p2, lx2)
      end
