c     check_limits_2D -- before each cell rebuild: wraps fluid particles
c     through the x-periodic boundary, parks particles that left the
c     container (lost particles), and grows or restores the number of
c     cell rows to cover the highest fluid particle.
c     Spec algorithm.md 11, 12, 17.15.
      subroutine check_limits_2D
      include 'common.2D'
      integer i, ilost, kk, ihigh
      integer*8 ncells
      real zmax_fluid, dz_top, rows, spanz, zmax_new

      zmax_fluid = 0.
      ilost = 0
      do i = nb + 1, np
         if (zp(i) .gt. zmax_fluid) zmax_fluid = zp(i)
         if (iflag(i) .eq. 1) then
            if (xp(i) .gt. xmax_container .or.
     &          xp(i) .lt. xmin_container .or.
     &          zp(i) .lt. zmin_container) then
               if (i_periodicOBs(1) .eq. 1 .and.
     &             zp(i) .gt. zmin_container) then
                  call check_limits_wrap_2D(i)
               else
                  ilost = ilost + 1
                  nlost = nlost + 1
                  write(6, 100) i, xp(i), zp(i)
                  write(6, 101) nlost, time
                  if (iRiemannSolver .eq. 1 .and. nlost .eq. 1)
     &                 write(6, '(a)') 'note: conservative Riemann'//
     &                 ' solver: as the legacy, a lost particle keeps'//
     &                 ' its momentum and moves on with its last'//
     &                 ' velocity (riemann-and-corrections.md 7.10,'//
     &                 ' 11 #14)'
                  iflag(i) = 0
                  xp(i) = xtrash
                  zp(i) = ztrash
                  up(i) = 0.
                  wp(i) = 0.
                  um1(i) = 0.
                  uo(i) = 0.
                  wm1(i) = 0.
                  wo(i) = 0.
               endif
            endif
         endif
      enddo
  100 format(' Particle out of limits: ', i8, ' last X position: ',
     &     e16.8, ' last Z-position: ', e16.8)
  101 format(' Number ', i8, ' time ', e16.8)

      if (i_periodicOBs(1) .eq. 1) then
         do i = nbf + 1, nb
            if (zp(i) .gt. zmax_fluid) zmax_fluid = zp(i)
            if (xp(i) .gt. xmax_container .or.
     &          xp(i) .lt. xmin_container) call check_limits_wrap_2D(i)
         enddo
      endif

c     ---- grid rows ----
      dz_top = zmax_fluid - zcontrol
      if (dz_top .gt. 0.) then
c        the rows are counted in single precision first: a count that is
c        not finite or reaches 2**24 is refused before it becomes an
c        integer (src_c/cell_grid.h), the cell count formed in 64 bits
         rows = dz_top*one_over_2h
         spanz = 16777216.
         if (rows .ge. 0. .and. rows .lt. 16777216.) then
            kk = int(rows) + 1
            zmax_new = zcontrol + two_h*real(kk)
            spanz = (zmax_new - zmin)*one_over_2h
         endif
         if (.not. (spanz .ge. 0. .and. spanz .lt. 16777216.)) then
            ihigh = nb + 1
            do i = nb + 2, np
               if (.not. (zp(i) .le. zp(ihigh))) ihigh = i
            enddo
            write(0, 103) itime, time, ihigh, zp(ihigh), xp(ihigh), ncx
            call exit(1)
         endif
         zmax = zmax_new
         ncz = int(spanz) + 1
         ncells = int(ncx, 8)*int(ncz, 8)
         if (ncells .gt. int(nct_max, 8)) then
            nct = int(min(ncells, int(huge(nct), 8)))
            write(0, 102) nct, nct_max
            call exit(1)
         endif
         nct = int(ncells)
         do i = nct_ini + 1, nct
            nc(i, 1) = 0
         enddo
      else
         zmax = zcontrol
         nct = nct_ini
         ncz = ncz_ini
      endif
  102 format(' SPHYSICS_2D: the cell grid grew to ', i8,
     &     ' cells, over the limit of ', i6,
     &     ' (fluid far above the container)')
  103 format(' SPHYSICS_2D: step ', i8, ', time ', es14.6,
     &     ' s: fluid particle ', i8, ' rose to z = ', es14.6,
     &     ' m (at x = ', es14.6, '): the cell grid would need more',
     &     ' than 16777216 rows of ', i8, ' cells: the run stops')

      if (ilost .ge. 100) then
         write(0, *) 'SPHYSICS_2D: ', ilost,
     &        ' particles left the domain in one step (limit 100);',
     &        ' stopping at time ', time
         call exit(1)
      endif
      if (ncz .lt. 1) then
         write(0, *) 'SPHYSICS_2D: no cell rows left (ncz < 1)'
         call exit(1)
      endif
      end
