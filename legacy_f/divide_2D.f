c     divide_2D -- appends particles n_start..n_end that are in the
c     domain (iflag = 1) to the cell lists of kind ikind (1 boundary,
c     2 fluid), in ascending index order.  Spec algorithm.md 5.1, 17.15
c     (cell of a particle).
      subroutine divide_2D(n_start, n_end, ikind)
      include 'common.2D'
      integer n_start, n_end, ikind
      integer k, icell, kcell, ii
      real dxp, dzp

      do k = n_start, n_end
         if (iflag(k) .ne. 0) then
            dxp = xp(k) - xmin
            dzp = zp(k) - zmin
            icell = int(dxp*one_over_2h) + 1
            kcell = int(dzp*one_over_2h) + 1
            if (i_periodicOBs(1) .eq. 1 .and. icell .gt. ncx)
     &           icell = ncx
            ii = icell + (kcell - 1)*ncx
            if (ii .lt. 1 .or. ii .gt. nct) then
               write(0, 100) k, xp(k), zp(k), ii, nct
               call exit(1)
            endif
            if (nc(ii, ikind) .ge. nplink_max) then
               write(0, 101) ii, nplink_max, k
               call exit(1)
            endif
            nc(ii, ikind) = nc(ii, ikind) + 1
            ibox(nc(ii, ikind), ii, ikind) = k
         endif
      enddo
  100 format(' SPHYSICS_2D: particle ', i8, ' at (', e16.8, ',',
     &     e16.8, ') falls in cell ', i8, ' outside the grid 1..', i8)
  101 format(' SPHYSICS_2D: cell ', i8, ' already holds ', i4,
     &     ' particles of one kind (legacy limit); particle ', i8)
      end
