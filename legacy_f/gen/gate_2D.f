      subroutine gate_2D
c     ------------------------------------------------------------------
c     Gate (spec deck-format.md 4.4, moving-boundaries.md 8.2): X_g,
c     [Z1, Z2] (double), velocity VX, VZ and start time (single); rows
c     k = nint(Z1/dz) .. nint(Z2/dz): (X_g, k dz), then the companion
c     (X_g + dx/2, (k + 1/2) dz) if (k + 1/2) dz <= Z2.  Both BCs; with
c     Monaghan BC the default sequential links (links_default_2D).
c     The record (first, last particle, VX VZ, tgate) goes to gate.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      double precision Xg, Z1, Z2
      integer k, ia

      if (ngate .ge. maxgate) call gen_fail(dk_lineno, 'add gate',
     &     'more than '//trim(fmt_int(maxgate))//' gates')
      ngate = ngate + 1
      it = 'gate x position'
      write(6,'(A)') ' Gate x position ?'
      call deck_read('D', trim(it))
      Xg = dk_vd(1)
      write(6,*) Xg
      gen_line = dk_ln(1)
      it = 'gate ZZmin, ZZmax'
      write(6,'(A)') ' Gate ZZmin, ZZmax ?'
      call deck_read('DD', trim(it))
      Z1 = dk_vd(1)
      Z2 = dk_vd(2)
      write(6,*) Z1, Z2
      if (Z2 .lt. Z1) call gen_fail(dk_ln(2), trim(it),
     &     'ZZmax is smaller than ZZmin')
      if (abs(Z1/dz) .gt. 1.d6 .or. abs(Z2/dz) .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the gate is more '//
     &     'than 1e6 spacings away from the origin')
      it = 'gate velocity VXgate, VZgate'
      write(6,'(A)') ' Gate velocity VXgate, VZgate ?'
      call deck_read('RR', trim(it))
      gt_vx(ngate) = dk_vr(1)
      gt_vz(ngate) = dk_vr(2)
      write(6,*) gt_vx(ngate), gt_vz(ngate)
      it = 'gate start time tgate'
      write(6,'(A)') ' Gate start time tgate ?'
      call deck_read('R', trim(it))
      gt_t(ngate) = dk_vr(1)
      write(6,*) gt_t(ngate)
      gen_item = 'gate'
      ia = np + 1
      do k = nint(Z1/dz), nint(Z2/dz)
         call add_particle(Xg, k*dz)
         if (IBC .eq. 1) iprev(np) = 0
         if ((k+0.5)*dz .le. Z2) then
            call add_particle(Xg + dx/2., (k+0.5)*dz)
            if (IBC .eq. 1) iprev(np) = 0
         endif
      end do
      gt_i1(ngate) = ia
      gt_i2(ngate) = np
      write(6,*) ' gate particles ', ia, ' to ', np
      end
