      subroutine trapezoid_2D(iline)
c     ------------------------------------------------------------------
c     Trapezoid obstacle (spec deck-format.md 4.2, moving-boundaries.md
c     8.5): corners (x1,z1) .. (x4,z4) in single; three faces sampled
c     at x = i dx: up-slope z = z1 + (x - x1) sigma1, top at z_top =
c     the last up-slope z rounded to single, down-slope z = z_top +
c     (x - x_e) sigma3 (x_e the last top x in single).  Dalrymple adds
c     the companion (x + dx/2, z + dz/2) after every point; Monaghan
c     links each face as an open polyline.  At most two trapezoids:
c     the legacy overflows its corner table on a third (spec 9 item
c     10), which is refused here (iline = the shape answer's line).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iline
      character*64 it
      integer j, i, ia, ja, itr
      double precision xx, zz
      real ztop, xe

      if (ntrap .ge. 2) call gen_fail(iline, 'obstacle shape',
     &     'a third trapezoid is not supported: the legacy corner '//
     &     'table holds two (its guard is ineffective, spec '//
     &     'moving-boundaries.md 9 item 10)')
      ntrap = ntrap + 1
      itr = ntrap
      do j = 1, 4
         it = 'trapezoid point '//trim(fmt_int(j))//' x, z'
         write(6,'(A)') ' Trapezoid '//trim(it)//' ?'
         call deck_read('RR', trim(it))
         tr_x(j, itr) = dk_vr(1)
         tr_z(j, itr) = dk_vr(2)
         write(6,*) tr_x(j, itr), tr_z(j, itr)
      end do
      gen_line = iline
      if (.not. (tr_x(1,itr) .lt. tr_x(2,itr) .and.
     &     tr_x(2,itr) .le. tr_x(3,itr) .and.
     &     tr_x(3,itr) .lt. tr_x(4,itr))) call gen_fail(iline,
     &     'trapezoid', 'the corners must satisfy x1 < x2 <= x3 < x4')
      tr_s1(itr) = (tr_z(2,itr) - tr_z(1,itr))/
     &     (tr_x(2,itr) - tr_x(1,itr))
      tr_s3(itr) = (tr_z(4,itr) - tr_z(3,itr))/
     &     (tr_x(4,itr) - tr_x(3,itr))
      gen_item = 'trapezoid'
      ia = np + 1
c --- up-slope face
      ja = np + 1
      zz = tr_z(1,itr)
      do i = nint(tr_x(1,itr)/dx), nint(tr_x(2,itr)/dx)
         xx = i*dx
         zz = tr_z(1,itr) + (xx - tr_x(1,itr))*tr_s1(itr)
         call trap_point_2D(xx, zz)
      end do
      if (IBC .eq. 1) call link_chain_2D(ja, np, 1)
      ztop = real(zz, 4)
c --- flat top
      ja = np + 1
      xx = tr_x(2,itr)
      do i = nint(tr_x(2,itr)/dx), nint(tr_x(3,itr)/dx)
         xx = i*dx
         call trap_point_2D(xx, dble(ztop))
      end do
      if (IBC .eq. 1) call link_chain_2D(ja, np, 1)
      xe = real(xx, 4)
c --- down-slope face
      ja = np + 1
      do i = nint(tr_x(3,itr)/dx), nint(tr_x(4,itr)/dx)
         xx = i*dx
         zz = ztop + (xx - xe)*tr_s3(itr)
         call trap_point_2D(xx, zz)
      end do
      if (IBC .eq. 1) call link_chain_2D(ja, np, 1)
      write(6,*) ' trapezoid particles ', ia, ' to ', np
      end
