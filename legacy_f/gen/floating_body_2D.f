      subroutine floating_body_2D
c     ------------------------------------------------------------------
c     One floating-body sub-block of the deck (spec deck-format.md
c     4.6): type, sizes, specific weight, bottom-left corner, centre-
c     of-gravity shift, U W, angle and Omega, friction.  Computes the
c     density, mass, inertia and centre (deck-format.md 5, the
c     floating-body rows), the angle theta (4.6 item 7), then the
c     particles (body_square_2D, body_antifer_2D; particle-generation.
c     md 4) and keeps the record of Floating_Bodies.txt (file-formats.
c     md 2.7).  All quantities single, as in the legacy.
c     Types 3 and 4 (and any other) stop the legacy generator after it
c     has written the small side files (exit status 0, G21, G22): here
c     they are refused before any file is written.  Type 2 (Antifer):
c     its moment of inertia follows deck-format.md 5, which is not the
c     legacy's (a note, notes_bodies_2D; docs/fidelity.md).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer itype, k, ln
      real bx, bz, top, sw, xBL, zBL, sx, sz, U, W, ang, Om, fric
      real rho_b, xm, th, ct, st, r, topl, bot, hgt, zG, xmin, zmin
      integer ib1, ib2, it1, it2, k1, k2, i0, lnd

      k = nfb + 1
      it = 'floating body type'
      write(6,'(A)') ' Type of floating body: 1 = square, '//
     &     '2 = Antifer ?'
      call deck_read('I', trim(it))
      itype = dk_vi(1)
      ln = dk_ln(1)
      write(6,*) itype
      if (itype .eq. 3) call gen_fail(ln, trim(it), 'body type 3 '//
     &     '(tetrapod): not coded in SPHysics: the legacy generator '//
     &     'prints "Invalid Option / Not yet coded" and stops '//
     &     '(status 0) with only the small side files written, no '//
     &     'INDAT or IPART (spec deck-format.md 4.6); refused here '//
     &     'so that no partial run folder is left; answer 1 or 2')
      if (itype .eq. 4) call gen_fail(ln, trim(it), 'body type 4 '//
     &     '(a new shape): not coded in SPHysics: the legacy '//
     &     'generator prints "You will need to write your own '//
     &     'subroutine for a new shape" and stops (status 0) with '//
     &     'only the small side files written, no INDAT or IPART '//
     &     '(spec deck-format.md 4.6); refused here so that no '//
     &     'partial run folder is left; answer 1 or 2')
      if (itype .ne. 1 .and. itype .ne. 2) call gen_fail(ln,
     &     trim(it), 'body type '//trim(fmt_int(itype))//' is not '//
     &     'a legacy option: the legacy generator prints "Invalid '//
     &     'Option / Not yet coded" and stops with only the small '//
     &     'side files written (spec deck-format.md 4.6); answer '//
     &     '1 (square) or 2 (Antifer)')
      top = 0.
      if (itype .eq. 1) then
         it = 'floating body X, Z dimensions'
         write(6,'(A)') ' Body dimensions X, Z ?'
         call deck_read('RR', trim(it))
         bx = dk_vr(1)
         bz = dk_vr(2)
         write(6,*) bx, bz
      else
         it = 'Antifer bottom length, top length, height'
         write(6,'(A)') ' Antifer bottom length, top length, '//
     &        'height ?'
         call deck_read('RRR', trim(it))
         bx = dk_vr(1)
         top = dk_vr(2)
         bz = dk_vr(3)
         write(6,*) bx, top, bz
         if (top .le. 0. .or. top .gt. bx) call gen_fail(dk_ln(2),
     &        trim(it), 'top length '//trim(fmt_real(top))//
     &        ' must lie in (0, bottom length]')
      endif
      lnd = dk_ln(1)
      if (bx .le. 0.) call gen_fail(dk_ln(1), trim(it), 'the '//
     &     'sizes must be > 0 (the solver divides by the mass and '//
     &     'the inertia)')
      if (bz .le. 0.) call gen_fail(dk_ln(1), trim(it), 'the '//
     &     'sizes must be > 0 (the solver divides by the mass and '//
     &     'the inertia)')
      it = 'floating body specific weight'
      write(6,'(A)') ' Specific weight of the body ?'
      call deck_read('R', trim(it))
      sw = dk_vr(1)
      write(6,*) sw
      if (sw .le. 0.) call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_real(sw))//' must be > 0 (the solver divides '//
     &     'by the body mass)')
      it = 'floating body bottom-left corner x, z'
      write(6,'(A)') ' Bottom-left corner x, z ?'
      call deck_read('RR', trim(it))
      xBL = dk_vr(1)
      zBL = dk_vr(2)
      write(6,*) xBL, zBL
      if (abs(xBL/dx) .gt. 1.d6 .or. abs(zBL/dz) .gt. 1.d6 .or.
     &     (xBL + bx)/dx .gt. 1.d6 .or. (zBL + bz)/dz .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the body is more than '//
     &     '1e6 spacings away from the origin')
      it = 'floating body centre-of-gravity shift x, z'
      write(6,'(A)') ' Shift of the centre of gravity x, z ?'
      call deck_read('RR', trim(it))
      sx = dk_vr(1)
      sz = dk_vr(2)
      write(6,*) sx, sz
      it = 'floating body initial U, W'
      write(6,'(A)') ' Initial velocity U, W ?'
      call deck_read('RR', trim(it))
      U = dk_vr(1)
      W = dk_vr(2)
      write(6,*) U, W
      it = 'floating body initial angle, Omega'
      write(6,'(A)') ' Initial angle (degrees), angular rate '//
     &     'Omega ?'
      call deck_read('RR', trim(it))
      ang = dk_vr(1)
      Om = dk_vr(2)
      write(6,*) ang, Om
      it = 'floating body friction coefficient'
      write(6,'(A)') ' Friction coefficient ?'
      call deck_read('R', trim(it))
      fric = dk_vr(1)
      write(6,*) fric

c --- angle (deck-format.md 4.6 item 7), density
      if (ang .gt. 180.) ang = ang - 360.
      th = ang*pi/180.
      ct = cos(th)
      st = sin(th)
      rho_b = rho0*sw
      gen_item = 'floating body'
      gen_line = ln
      i0 = np + 1
      nfb = k
      fb_ln(k) = ln
      fb_X(k) = bx
      fb_Z(k) = bz
      fb_rho(k) = rho_b
      fb_sw(k) = sw
      fb_mu(k) = fric
      fb_U(k) = U
      fb_W(k) = W
      fb_Om(k) = Om
      fb_type(k) = itype
      fb_ct(k) = ct
      fb_st(k) = st

      if (itype .eq. 1) then
c ---    square: mass, centre (typed corner), inertia (deck-format 5)
         xm = rho_b*(bx*bz)
         fb_M(k) = xm
         fb_xc(k) = (xBL + 0.5*bx) + sx
         fb_zc(k) = (zBL + 0.5*bz) + sz
         fb_I(k) = (xm*(bx*bx + bz*bz))/12.
         fb_I(k) = fb_I(k) + xm*(sx*sx + sz*sz)
         call body_square_2D(k, xBL, zBL, bx, bz, ct, st)
      else
c ---    Antifer: sizes and corner snapped to the grid (deck-format 5)
         r = 0.5*(1. - top/bx)
         ib1 = nint(xBL/dx)
         ib2 = nint((xBL + bx)/dx)
         it1 = nint((xBL + r*bx)/dx)
         it2 = nint((xBL + bx - r*bx)/dx)
         k1 = nint(zBL/dz)
         k2 = nint((zBL + bz)/dz)
         if (k2 .le. k1) call gen_fail(lnd, 'Antifer '//
     &        'bottom length, top length, height', 'the height '//
     &        'snaps to 0 spacings (nint of the corner and top '//
     &        'over dz): the legacy slope step divides by 0')
         bot = real((ib2 - ib1)*dx, 4)
         topl = real((it2 - it1)*dx, 4)
         hgt = real((k2 - k1)*dz, 4)
         xmin = real(ib1*dx, 4)
         zmin = real(k1*dz, 4)
         xm = rho_b*0.5*hgt*(bot + topl)
         fb_M(k) = xm
         fb_I(k) = rho_b*(16.*hgt*hgt*topl*bot + 4.*hgt*hgt*bot*bot
     &        + 4.*hgt*hgt*topl*topl + 3.*topl**4
     &        + 6.*topl*topl*bot*bot + 6.*topl**3*bot
     &        + 6.*topl*bot**3 + 3.*bot**4)/(144.*(topl + bot))
         fb_I(k) = fb_I(k) + xm*(sx*sx + sz*sz)
         fb_x0(k) = xmin
         fb_z0(k) = zmin
         fb_bot(k) = bot
         fb_top(k) = topl
         fb_hgt(k) = hgt
         fb_rb(k) = r*bx
         zG = hgt*(2.*topl + bot)/(3.*(topl + bot))
         fb_xc(k) = xmin + 0.5*bot*ct - zG*st + sx
         fb_zc(k) = zmin + 0.5*bot*st + zG*ct + sz
         call body_antifer_2D(k, xmin, zmin, r*bx, k2 - k1,
     &        it2 - it1, ct, st)
      endif
      fb_last(k) = np
      write(6,*) ' floating body ', k, ' particles ', i0, ' to ', np
      write(6,*) ' mass, inertia ', fb_M(k), fb_I(k)
      write(6,*) ' centre ', fb_xc(k), fb_zc(k)
      end
