c     coh_cal_celij -- neighbour-cell visit (j1, j2) of the adhesion and
c     cohesion pass: particles of kind kind_p1 in j1 against kinds
c     ini_kind_p2..2 in j2, as in the force evaluation (thesis Appendix
c     A; spec microsph.md 3).
      subroutine coh_cal_celij(j1, j2, kind_p1, ini_kind_p2, lx2)
      include 'common.2D'
      integer j1, j2, kind_p1, ini_kind_p2, lx2

      call msph_celij_2D(8, j1, j2, kind_p1, ini_kind_p2, lx2)
      end
