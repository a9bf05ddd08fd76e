c     keep_list_2D -- saves (iop = 1) or restores (iop = 2) the cell
c     counts of the fixed boundary particles 1..nbf, so that moving
c     boundary particles can be re-appended to the boundary lists at
c     every rebuild.  Spec algorithm.md 2 item 13, 5.1.
      subroutine keep_list_2D(iop)
      include 'common.2D'
      integer iop
      integer i

      if (iop .eq. 1) then
         do i = 1, nct
            nc_keep(i) = nc(i, 1)
         enddo
      else
         do i = 1, nct_ini
            nc(i, 1) = nc_keep(i)
         enddo
      endif
      end
