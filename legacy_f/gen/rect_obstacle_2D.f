      subroutine rect_obstacle_2D
c     ------------------------------------------------------------------
c     Rectangular obstacle (spec deck-format.md 4.2, moving-boundaries.
c     md 8.4).  dx1 = dx/ndens, dz1 = dz/ndens (single); face angle s
c     (single radians), cot = 0 for 90 degrees; column base
c     Z_inf = max(Z1, h_i) in single with h_i = ((i-i0) dx1) tan(beta)
c     (i0 = nint(vlx1/dx1): the BEACH toe, 0 in a BOX).
c     Dalrymple: point P and the companion half a spacing below and to
c     the left; kind 1 every node (companion tested against X_top and
c     1.01 Z2), kind 2 the outline only.  Monaghan (kind 2 only): four
c     single-layer faces with links.  The record goes to obstacle.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer kind, ndens, i, k, N1, N2, L1, L2, i0, ia, ie, j, kb
      double precision X1, X2, Z1, Z2, Xtop, xx, zz
      real sdeg, s, cot, dx1, dz1, hi, Zinf, Zinf2, tb
      logical outl

      if (nrect .ge. maxrect) call gen_fail(dk_lineno,
     &     'add obstacle', 'more than '//trim(fmt_int(maxrect))//
     &     ' rectangular obstacles')
      it = 'rectangular obstacle kind'
      write(6,'(A)') ' 1 = solid, 2 = with solid walls ?'
      call deck_read('I', trim(it))
      kind = dk_vi(1)
      write(6,*) kind
      gen_line = dk_ln(1)
      if (kind .ne. 1 .and. kind .ne. 2) call gen_fail(dk_ln(1),
     &     trim(it), 'answer '//trim(fmt_int(kind))//
     &     ' is not 1 or 2')
      if (kind .eq. 1 .and. IBC .eq. 1) call gen_fail(dk_ln(1),
     &     trim(it), 'answer 1 (solid) is not allowed with the '//
     &     'Monaghan BC (legacy stop: Invalid Option with Monaghan BC)')
      it = 'obstacle point density ndens'
      write(6,'(A)') ' Point density ndens ?'
      call deck_read('I', trim(it))
      ndens = dk_vi(1)
      write(6,*) ndens
      if (ndens .lt. 1) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(ndens))//' must be >= 1')
      it = 'obstacle XMin, XMax'
      write(6,'(A)') ' Obstacle XMin, XMax ?'
      call deck_read('DD', trim(it))
      X1 = dk_vd(1)
      X2 = dk_vd(2)
      write(6,*) X1, X2
      if (X2 .lt. X1) call gen_fail(dk_ln(2), trim(it),
     &     'XMax is smaller than XMin')
      it = 'obstacle ZMin, ZMax'
      write(6,'(A)') ' Obstacle ZMin, ZMax ?'
      call deck_read('DD', trim(it))
      Z1 = dk_vd(1)
      Z2 = dk_vd(2)
      write(6,*) Z1, Z2
      if (Z2 .lt. Z1) call gen_fail(dk_ln(2), trim(it),
     &     'ZMax is smaller than ZMin')
      it = 'obstacle face inclination'
      write(6,'(A)') ' Inclination of the faces (degrees, 90 = '//
     &     'vertical) ?'
      call deck_read('R', trim(it))
      sdeg = dk_vr(1)
      write(6,*) sdeg
      if (sdeg .le. 0. .or. sdeg .ge. 180.) call gen_fail(dk_ln(1),
     &     trim(it), 'answer '//trim(fmt_real(sdeg))//
     &     ' must lie strictly between 0 and 180 degrees')
      dx1 = real(dx/ndens, 4)
      dz1 = real(dz/ndens, 4)
      if (abs(X1/dx1) .gt. 1.d6 .or. abs(X2/dx1) .gt. 1.d6 .or.
     &    abs(Z1/dz1) .gt. 1.d6 .or. abs(Z2/dz1) .gt. 1.d6)
     &     call gen_fail(dk_ln(1), 'obstacle', 'the obstacle is '//
     &     'more than 1e6 spacings away from the origin')
      s = sdeg*pi/180.
      if (s .eq. pi/2.) then
         cot = 0.
         Xtop = 1.01*X2
      else
         cot = 1./tan(s)
         Xtop = 1.01*(X2 + (nint(Z2/dz1)*dx1)*cot)
      endif
      i0 = nint(vlx1/dx1)
      N1 = nint(X1/dx1)
      N2 = nint(X2/dx1)
      L2 = nint(Z2/dz1)
      gen_item = 'rectangular obstacle'
c     the floor under a column: the BEACH slope from its toe; a BOX
c     obstacle ignores the floor inclination (8.4: 0 in a BOX)
      if (i_geometry .eq. 2) then
         tb = tan_beta
      else
         tb = 0.
      endif
      ia = np + 1
      Zinf = real(Z1, 4)

      if (IBC .ne. 1) then
         do i = N1, N2
            hi = ((i-i0)*dx1)*tb
            Zinf = real(max(Z1, dble(hi)), 4)
            L1 = nint(Zinf/dz1)
            do k = L1, L2
               outl = i .eq. N1 .or. i .eq. N2 .or. k .eq. L1 .or.
     &              k .eq. L2
               if (kind .eq. 1 .or. outl) then
                  xx = X1 + ((i-N1)*dx1) + (((k-L1)*cot)*dx1)
                  zz = Zinf + ((k-L1)*dz1)
                  call add_particle(xx, zz)
                  xx = X1 + ((i-N1-0.5)*dx1) + (((k-L1)*cot)*dx1)
                  zz = Zinf + ((k-L1-0.5)*dz1)
                  if (outl .or. (xx .le. Xtop .and.
     &                 zz .le. 1.01*Z2)) call add_particle(xx, zz)
               endif
            end do
         end do
      else
c        left face, column N1, linked forward
         hi = ((N1-i0)*dx1)*tb
         Zinf = real(max(Z1, dble(hi)), 4)
         L1 = nint(Zinf/dz1)
         j = np + 1
         do k = L1, L2
            call add_particle(X1 + (((k-L1)*cot)*dx1),
     &           dble(k*dz1))
         end do
         call link_chain_2D(j, np, 1)
c        right face, column N2, linked backward
         hi = ((N2-i0)*dx1)*tb
         Zinf = real(max(Z1, dble(hi)), 4)
         L1 = nint(Zinf/dz1)
         j = np + 1
         do k = L1, L2
            call add_particle(X1 + ((N2-N1)*dx1) +
     &           (((k-L1)*cot)*dx1), dble(k*dz1))
         end do
         call link_chain_2D(j, np, -1)
c        bottom face (backward), top face (forward)
         kb = nint(Z1/dz1)
         j = np + 1
         do i = N1, N2
            call add_particle(X1 + ((i-N1)*dx1) +
     &           (((kb-L1)*cot)*dx1), dble(kb*dz1))
         end do
         call link_chain_2D(j, np, -1)
         j = np + 1
         do i = N1, N2
            call add_particle(X1 + ((i-N1)*dx1) +
     &           (((L2-L1)*cot)*dx1), dble(L2*dz1))
         end do
         call link_chain_2D(j, np, 1)
      endif
      ie = np
      Zinf2 = Zinf
      nrect = nrect + 1
      ob_x1(nrect) = X1
      ob_x2(nrect) = X2
      ob_zinf(nrect) = Zinf2
      ob_z2(nrect) = Z2
      ob_s(nrect) = s
      write(6,*) ' obstacle particles ', ia, ' to ', ie
      end
