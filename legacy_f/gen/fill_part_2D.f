      subroutine fill_part_2D
c     ------------------------------------------------------------------
c     One rectangular fill region (initial configuration 2), exactly as
c     the legacy generator does it (particle-generation.md 5):
c       * columns i = i1..i2 with i1 = nint(XMin/dx), i2 = nint(XMax/dx)
c         at X1 + (i-i1)*dx, X1 = XMin unless i1*dx is inside a narrow
c         window above XMin;
c       * every column starts at z = min(0, floor of the column measured
c         from the first column) - the typed ZMin has no effect;
c       * the top Z2 = nint(ZMax/dz)*dz is capped at h_SWL;
c       * SC candidates must pass the four tests a-d; BCC companions
c         only the x/z limits (Dalrymple) or also a-d (Monaghan);
c       * hydrostatic density from the region's own Z2;
c       * the Micro-SPH fluid_offset and cylinders apply (add_fluid).
c     The recalculated limits of the last region are kept for the
c     boundary-pressure correction.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      double precision XX1, XX2, ZZ1, ZZ2, X1, X2, Z1, Z2
      double precision x, z, xc, zc
      real X2s, Z2s, bcol, Zb, Zinf, bx
      integer i1, i2, i, k, klo, khi, nstart, nsc, nbcc
      logical ok, fill_exclude_2D
      external fill_exclude_2D

c --- the region
      it = 'fill region '//trim(fmt_int(nfill))//' XMin, XMax'
      write(6,'(A)') ' Box containing particles: XMin, XMax ?'
      call deck_read('DD', trim(it))
      XX1 = dk_vd(1)
      XX2 = dk_vd(2)
      write(6,*) XX1, XX2
      if (XX2 .lt. XX1) call gen_fail(dk_ln(2), trim(it),
     &     'XMax is smaller than XMin')
      if (abs(XX1/dx) .gt. 1.d6 .or. abs(XX2/dx) .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the region is more '//
     &     'than 1e6 spacings away from the origin')
      it = 'fill region '//trim(fmt_int(nfill))//' ZMin, ZMax'
      write(6,'(A)') ' Box containing particles: ZMin, ZMax ?'
      call deck_read('DD', trim(it))
      ZZ1 = dk_vd(1)
      ZZ2 = dk_vd(2)
      ln_fluid = dk_ln(1)
      write(6,*) ZZ1, ZZ2
      if (ZZ2 .lt. ZZ1) call gen_fail(dk_ln(2), trim(it),
     &     'ZMax is smaller than ZMin')
      if (abs(ZZ1/dz) .gt. 1.d6 .or. abs(ZZ2/dz) .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the region is more '//
     &     'than 1e6 spacings away from the origin')

c --- recalculated limits
      i1 = nint(XX1/dx)
      i2 = nint(XX2/dx)
      X2s = real(XX2, 4)
      Z2s = real(ZZ2, 4)
      X2 = i2*dx
      if (i1*dx .ge. XX1 + 0.99*vnorm_mass*0.5*dx .and.
     &    i1*dx .le. XX1 + vnorm_mass*0.5*dx) then
         X1 = i1*dx
      else
         X1 = XX1
      endif
      Z2 = nint(ZZ2/dz)*dz
      if (Z2 .gt. h_SWL) Z2 = h_SWL
      if (IBC .eq. 1) then
         Z1 = (nint(ZZ1/dz)-0.5)*dz
      else
         Z1 = nint(ZZ1/dz)*dz
      endif
      write(6,*) ' recalculated box: X ', X1, X2
      write(6,*) '                   Z ', Z1, Z2
      write(6,*) ' points in x: ', i2-i1+1
      fX1 = X1
      fX2 = X2
      fZ1 = Z1
      fZ2 = Z2

c --- columns and rows
      gen_item = 'fill region '//trim(fmt_int(nfill))
      gen_line = ln_fluid
      nstart = np
      nsc = 0
      nbcc = 0
      Zb = 0.
      do i = i1, i2
         bcol = real((i-i1)*dx*tan_fill, 4)
         if (i .eq. i1 .and. 0. .lt. Z1) Zb = bcol
         Zinf = min(Zb, bcol)
         klo = int(Zinf/dz)
         khi = int(Z2/dz)
         if (khi*dz .lt. Z2s) khi = khi + 1
         do k = klo, khi
            x = X1 + (i-i1)*dx
            z = Zinf + (k-klo)*dz
            if (fill_exclude_2D(x, z)) goto 50
            bx = real((x - i1*dx)*tan_fill, 4)
            ok = z .gt. 1.001*bx + 0.25*dz .and.
     &           z .lt. 1.001*Z2 .and.
     &           x .gt. 0.999*XX1 .and.
     &           x .lt. 0.999*X2s + 0.5*dx
            if (ok) then
               call add_fluid(x, z, ok)
               if (ok) then
                  call hydrostatic_2D(z, Z2, rhop(np), pp(np), pm(np))
                  nsc = nsc + 1
               endif
            endif
            if (lattice .eq. 2) then
               xc = X1 + (i-i1+0.5)*dx
               zc = Zinf + (k-klo+0.5)*dz
               ok = xc .le. 1.001*X2 .and. zc .le. 1.001*Z2
               if (ok .and. IBC .eq. 1) then
                  bx = real((xc - i1*dx)*tan_fill, 4)
                  ok = zc .gt. 1.001*bx + 0.25*dz .and.
     &                 zc .lt. 1.001*Z2 .and.
     &                 xc .gt. 0.999*XX1 .and.
     &                 xc .lt. 0.999*X2s + 0.5*dx
               endif
               if (ok) then
                  call add_fluid(xc, zc, ok)
                  if (ok) then
                     call hydrostatic_2D(zc, Z2, rhop(np), pp(np),
     &                    pm(np))
                     nbcc = nbcc + 1
                  endif
               endif
            endif
 50         continue
         end do
      end do
      write(6,*) ' region ', nfill, ': ', np-nstart,
     &     ' fluid particles (SC ', nsc, ', BCC ', nbcc, ')'
      end
