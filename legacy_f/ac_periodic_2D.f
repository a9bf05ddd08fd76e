c     ac_periodic_2D -- the x-periodic wrap-around visits of one pass,
c     after its self visits, as three loops in the legacy order: last
c     column to first column (same row, then next row) for rows
c     1..ncz-1; the top-right cell to the first column of its row;
c     first column to the last column of the next row.  The column flag
c     lx2 tells periodicityCorrection_2D which way to correct.
c     Spec algorithm.md 12 (third bullet).
      subroutine ac_periodic_2D(iwhat, kind_p1, ini_kind_p2)
      include 'common.2D'
      integer iwhat, kind_p1, ini_kind_p2
      integer lz, j1, lx2

      lx2 = ncx + 1
      do lz = 1, ncz - 1
         j1 = ncx + (lz - 1)*ncx
         if (nc(j1, kind_p1) .gt. 0) then
            call celij_2D(iwhat, j1, j1 + 1 - ncx, kind_p1,
     &           ini_kind_p2, lx2)
            call celij_2D(iwhat, j1, j1 + 1, kind_p1, ini_kind_p2, lx2)
         endif
      enddo
      j1 = ncx*ncz
      if (nc(j1, kind_p1) .gt. 0)
     &     call celij_2D(iwhat, j1, j1 + 1 - ncx, kind_p1,
     &     ini_kind_p2, lx2)
      lx2 = 2
      do lz = 1, ncz - 1
         j1 = 1 + (lz - 1)*ncx
         if (nc(j1, kind_p1) .gt. 0)
     &        call celij_2D(iwhat, j1, j1 + 2*ncx - 1, kind_p1,
     &        ini_kind_p2, lx2)
      enddo
      end
