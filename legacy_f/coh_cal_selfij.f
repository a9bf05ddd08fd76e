c     coh_cal_selfij -- same-cell visit of cell j1 of the adhesion and
c     cohesion pass: boundary-fluid pairs (kind_p1 = 1) or fluid pairs
c     (kind_p1 = 2) (thesis Appendix A; spec microsph.md 3).
      subroutine coh_cal_selfij(j1, kind_p1)
      include 'common.2D'
      integer j1, kind_p1

      call msph_self_2D(8, j1, kind_p1)
      end
