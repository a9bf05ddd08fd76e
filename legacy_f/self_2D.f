c     self_2D -- one same-cell visit of cell j1, dispatched like
c     celij_2D (floating bodies: the FloatingBodies variants).
      subroutine self_2D(iwhat, j1, kind_p1, ini_kind_p2)
      include 'common.2D'
      integer iwhat, j1, kind_p1, ini_kind_p2

      if (iwhat .eq. 1 .and. num_FB .gt. 0) then
         if (IBC .eq. 1 .and. iRiemannSolver .eq. 1) then
            call self_BC_Monaghan_FloatingBodies_RiemannConservative_2D
     &           (j1, kind_p1, ini_kind_p2)
         else if (IBC .eq. 1) then
            call self_BC_Monaghan_FloatingBodies_2D(j1, kind_p1,
     &           ini_kind_p2)
         else
            call self_BC_Dalrymple_FloatingBodies_2D(j1, kind_p1,
     &           ini_kind_p2)
         endif
      else if (iwhat .eq. 1) then
         if (IBC .eq. 1 .and. iRiemannSolver .eq. 1) then
            call self_BC_Monaghan_RiemannConservative_2D(j1, kind_p1,
     &           ini_kind_p2)
         else if (IBC .eq. 1 .and. iRiemannSolver .eq. 2) then
            call self_BC_Monaghan_RiemannNonConservative_2D(j1,
     &           kind_p1, ini_kind_p2)
         else if (IBC .eq. 1) then
            call self_BC_Monaghan_2D(j1, kind_p1, ini_kind_p2)
         else
            call self_BC_Dalrymple_2D(j1, kind_p1, ini_kind_p2)
         endif
      else if (iwhat .eq. 2) then
         call pre_self_Shepard_2D(j1)
      else if (iwhat .le. 4) then
         call pre_self_MLS_2D(iwhat - 2, j1)
      else if (iwhat .eq. 5) then
         call color_cal_selfij(j1)
      else if (iwhat .eq. 6) then
         call norm_cal_selfij(j1)
      else if (iwhat .eq. 7) then
         call div_cal_selfij(j1)
      else if (iwhat .eq. 9) then
         call pre_self_KGC_2D(j1, kind_p1, ini_kind_p2)
      else if (iwhat .eq. 10) then
         call wall_cal_selfij(j1, kind_p1)
      else
         call coh_cal_selfij(j1, kind_p1)
      endif
      end
