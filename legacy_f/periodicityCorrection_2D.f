c     periodicityCorrection_2D -- x-periodic correction of the pair
c     separation drx = x_i - x_j in a neighbour visit whose column flag
c     is lx2 (column of the visiting cell plus one).  The sums are
c     formed in double from the container limits and rounded to single
c     before being stored, in both XZ kinds.  Spec algorithm.md 12,
c     17.9.
      subroutine periodicityCorrection_2D(i, j, drx, lx2)
      include 'common.2D'
      integer i, j, lx2
      real(kind_p) drx
      real sdrx

      if (lx2 .gt. ncx .and. drx .gt. four_h) then
         sdrx = (xmax_container_double - xp(i))
     &        + (xp(j) - xmin_container_double)
         drx = -sdrx
      else if (lx2 .lt. 3 .and. drx .lt. -four_h) then
         sdrx = (xp(i) - xmin_container_double)
     &        + (xmax_container_double - xp(j))
         drx = sdrx
      endif
      end
