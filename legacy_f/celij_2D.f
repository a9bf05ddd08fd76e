c     celij_2D -- one neighbour-cell visit (j1, j2), dispatched on what
c     the pair loop computes (iwhat, see cell_pairs_2D) and, for the
c     force evaluation, on the boundary treatment IBC and on floating
c     bodies (the FloatingBodies variants).  The legacy build linked
c     one celij_BC_* file instead (spec deck-format.md 7;
c     floating-bodies.md 3).
      subroutine celij_2D(iwhat, j1, j2, kind_p1, ini_kind_p2, lx2)
      include 'common.2D'
      integer iwhat, j1, j2, kind_p1, ini_kind_p2, lx2

      if (iwhat .eq. 1 .and. num_FB .gt. 0) then
         if (IBC .eq. 1 .and. iRiemannSolver .eq. 1) then
            call celij_BC_Monaghan_FloatingBodies_RiemannConservative_2D
     &           (j1, j2, kind_p1, ini_kind_p2, lx2)
         else if (IBC .eq. 1) then
            call celij_BC_Monaghan_FloatingBodies_2D(j1, j2, kind_p1,
     &           ini_kind_p2, lx2)
         else
            call celij_BC_Dalrymple_FloatingBodies_2D(j1, j2, kind_p1,
     &           ini_kind_p2, lx2)
         endif
      else if (iwhat .eq. 1) then
         if (IBC .eq. 1 .and. iRiemannSolver .eq. 1) then
            call celij_BC_Monaghan_RiemannConservative_2D(j1, j2,
     &           kind_p1, ini_kind_p2, lx2)
         else if (IBC .eq. 1 .and. iRiemannSolver .eq. 2) then
            call celij_BC_Monaghan_RiemannNonConservative_2D(j1, j2,
     &           kind_p1, ini_kind_p2, lx2)
         else if (IBC .eq. 1) then
            call celij_BC_Monaghan_2D(j1, j2, kind_p1, ini_kind_p2,
     &           lx2)
         else
            call celij_BC_Dalrymple_2D(j1, j2, kind_p1, ini_kind_p2,
     &           lx2)
         endif
      else if (iwhat .eq. 2) then
         call pre_celij_Shepard_2D(j1, j2, lx2)
      else if (iwhat .le. 4) then
         call pre_celij_MLS_2D(iwhat - 2, j1, j2, lx2)
      else if (iwhat .eq. 5) then
         call color_cal_celij(j1, j2, lx2)
      else if (iwhat .eq. 6) then
         call norm_cal_celij(j1, j2, lx2)
      else if (iwhat .eq. 7) then
         call div_cal_celij(j1, j2, lx2)
      else if (iwhat .eq. 9) then
         call pre_celij_KGC_2D(j1, j2, kind_p1, ini_kind_p2, lx2)
      else if (iwhat .eq. 10) then
         call wall_cal_celij(j1, j2, kind_p1, ini_kind_p2, lx2)
      else
         call coh_cal_celij(j1, j2, kind_p1, ini_kind_p2, lx2)
      endif
      end
