c     cell_pairs_2D -- visits the neighbour pairs of the cell lists in
c     the legacy order, which fixes the summation order and so the bits
c     (spec algorithm.md 5.2, 12):
c       pass A from boundary cells (partner kind fluid), then pass B
c       from fluid cells (partner kinds boundary, then fluid); within a
c       pass, cells row by row with visits E, N, NW, NE, then the self
c       visits of every cell, then (x-periodic runs) the wrap-around
c       visits of ac_periodic_2D.
c     iwhat selects what a visited pair does: 1 force evaluation
c     (celij_2D / self_2D by boundary treatment), 2 Shepard filter,
c     3 and 4 the two MLS passes, 5 colour, 6 normal, 7 curvature,
c     8 adhesion and cohesion (Micro-SPH), 9 the KGC matrix pass
c     (riemann-and-corrections.md 3.1).  The filters and the colour,
c     normal and curvature passes only use fluid pairs (17.14,
c     microsph.md 2), so for them pass A and the boundary partners,
c     which contribute nothing, are not visited.
      subroutine cell_pairs_2D(iwhat)
      include 'common.2D'
      integer iwhat
      integer kind_p1, kind_first, ini_kind_p2, lx, lz, lx2, j1, j2
      logical fluid_only

      fluid_only = iwhat .ge. 2 .and. iwhat .le. 7
      kind_first = 1
      if (fluid_only) kind_first = 2
      do kind_p1 = kind_first, 2
         if (kind_p1 .eq. 1 .or. fluid_only) then
            ini_kind_p2 = 2
         else
            ini_kind_p2 = 1
         endif
         do lz = 1, ncz
            do lx = 1, ncx
               j1 = lx + (lz - 1)*ncx
               if (nc(j1, kind_p1) .gt. 0) then
                  lx2 = lx + 1
                  if (lx2 .le. ncx)
     &                 call celij_2D(iwhat, j1, j1 + 1, kind_p1,
     &                 ini_kind_p2, lx2)
                  if (lz .lt. ncz) then
                     j2 = j1 + ncx
                     call celij_2D(iwhat, j1, j2, kind_p1,
     &                    ini_kind_p2, lx2)
                     if (lx .gt. 1)
     &                    call celij_2D(iwhat, j1, j2 - 1, kind_p1,
     &                    ini_kind_p2, lx2)
                     if (lx2 .le. ncx)
     &                    call celij_2D(iwhat, j1, j2 + 1, kind_p1,
     &                    ini_kind_p2, lx2)
                  endif
               endif
            enddo
         enddo

         do j1 = 1, nct
            if (nc(j1, kind_p1) .gt. 0)
     &           call self_2D(iwhat, j1, kind_p1, ini_kind_p2)
         enddo

         if (i_periodicOBs(1) .eq. 1)
     &        call ac_periodic_2D(iwhat, kind_p1, ini_kind_p2)
      enddo
      end
