c     ini_divide_2D -- empties the cell lists of kind ikind (1
c     boundary, 2 fluid) in cells 1..nct before they are refilled by
c     divide_2D.  Spec algorithm.md 5.1.
      subroutine ini_divide_2D(ikind)
      include 'common.2D'
      integer ikind
      integer i

      do i = 1, nct
         nc(i, ikind) = 0
      enddo
      end
