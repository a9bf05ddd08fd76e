c     wall_cal_selfij -- same-cell visit of cell j1 of the Adami wall
c     pass: boundary-fluid pairs (kind_p1 = 1) or fluid pairs
c     (kind_p1 = 2, which add nothing) (docs/microsph.md "Wall
c     treatment").
      subroutine wall_cal_selfij(j1, kind_p1)
      include 'common.2D'
      integer j1, kind_p1

      call msph_self_2D(10, j1, kind_p1)
      end
