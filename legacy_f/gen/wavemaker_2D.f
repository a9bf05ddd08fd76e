      subroutine wavemaker_2D
c     ------------------------------------------------------------------
c     Wavemaker sub-block (spec deck-format.md 4.3, moving-boundaries.
c     md 8.3).  Dalrymple: rows k = nint(Z1/dz) .. nint(Z2/dz); a point
c     (X(k dz), k dz) only if k dz > Z1, then the companion
c     (X + dx/2, (k + 1/2) dz) if (k + 1/2) dz <= Z2, X being the paddle
c     x last computed for a point (legacy defect 9 item 4: for the
c     first row on the grid it is stale, x_stale: 0 for the first
c     wavemaker of the run, the previous one's last x afterwards).
c     Monaghan: one column, no k dz > Z1 test, linked downward.
c     The record goes to wavemaker (the first) or fort.66 (the others).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      double precision Z1, Z2, zz, paddle_x_2D
      external paddle_x_2D
      integer itype, n, k, ia, iw, lnf, lt1
      real v

      if (nwm .ge. maxwm) call gen_fail(dk_lineno, 'add wavemaker',
     &     'more than '//trim(fmt_int(maxwm))//' wavemakers')
      nwm = nwm + 1
      iw = nwm
      it = 'paddle type'
      write(6,'(A)') ' Paddle: 1 = piston, 2 = piston-flap, '//
     &     '3 = piston with prescribed motion'
      call deck_read('I', trim(it))
      itype = dk_vi(1)
      write(6,*) itype
      gen_line = dk_ln(1)
      if (itype .lt. 1 .or. itype .gt. 3) call gen_fail(dk_ln(1),
     &     trim(it), 'answer '//trim(fmt_int(itype))//
     &     ' is not one of 1, 2, 3 (legacy stop)')
      wm_type(iw) = itype
      it = 'paddle centre X_PaddleCentre'
      write(6,'(A)') ' X_PaddleCentre ?'
      call deck_read('R', trim(it))
      wm_xc(iw) = dk_vr(1)
      write(6,*) wm_xc(iw)
      wm_swl(iw) = 0.
      wm_flap(iw) = 0.
      wm_name(iw) = 'noPaddleFileName'
      if (itype .eq. 2) then
         it = 'paddle_SWL'
         write(6,'(A)') ' paddle_SWL ?'
         call deck_read('R', trim(it))
         wm_swl(iw) = dk_vr(1)
         write(6,*) wm_swl(iw)
         it = 'flap_length'
         write(6,'(A)') ' flap_length ?'
         call deck_read('R', trim(it))
         wm_flap(iw) = dk_vr(1)
         write(6,*) wm_flap(iw)
         if (wm_flap(iw) + wm_swl(iw) .eq. 0.) call gen_fail(
     &        dk_ln(1), trim(it), 'flap_length + paddle_SWL is 0')
      else if (itype .eq. 3) then
         it = 'paddle motion file name'
         write(6,'(A)') ' Name of the paddle motion file ?'
         call deck_word(wm_name(iw), trim(it))
         write(6,*) trim(wm_name(iw))
         lnf = dk_lineno
         call paddle_file_2D(wm_name(iw), lnf, wm_xf(iw))
         it = 'paddle_SWL'
         write(6,'(A)') ' paddle_SWL ?'
         call deck_read('R', trim(it))
         wm_swl(iw) = dk_vr(1)
         write(6,*) wm_swl(iw)
      endif
      it = 'wavemaker ZZmin, ZZmax'
      write(6,'(A)') ' Wavemaker ZZmin, ZZmax ?'
      call deck_read('DD', trim(it))
      Z1 = dk_vd(1)
      Z2 = dk_vd(2)
      write(6,*) Z1, Z2
      if (Z2 .lt. Z1) call gen_fail(dk_ln(2), trim(it),
     &     'ZZmax is smaller than ZZmin')
      if (abs(Z1/dz) .gt. 1.d6 .or. abs(Z2/dz) .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the paddle is more '//
     &     'than 1e6 spacings away from the origin')
      it = 'twavemaker'
      write(6,'(A)') ' Wavemaker start time twavemaker ?'
      call deck_read('R', trim(it))
      wm_tw(iw) = dk_vr(1)
      write(6,*) wm_tw(iw)
      it = 'number of frequencies Nfreq'
      write(6,'(A)') ' Number of frequencies Nfreq ?'
      call deck_read('I', trim(it))
      wm_nf(iw) = dk_vi(1)
      write(6,*) wm_nf(iw)
      if (wm_nf(iw) .lt. 1 .or. wm_nf(iw) .gt. maxfq)
     &     call gen_fail(dk_ln(1), trim(it), 'answer '//
     &     trim(fmt_int(wm_nf(iw)))//' must lie between 1 and '//
     &     trim(fmt_int(maxfq)))
      wm_str(iw) = 0.
      do n = 1, wm_nf(iw)
         if (itype .eq. 1) then
            it = 'amplitude A('//trim(fmt_int(n))//')'
         else
            it = 'stroke ('//trim(fmt_int(n))//')'
         endif
         write(6,'(A)') ' '//trim(it)//' ?'
         call deck_read('R', trim(it))
         v = dk_vr(1)
         write(6,*) v
         if (itype .eq. 1) then
            wm_A(n, iw) = v
            wm_str(iw) = 2.*v
         else
            wm_A(n, iw) = 0.
            wm_str(iw) = v
         endif
         it = 'period T('//trim(fmt_int(n))//')'
         write(6,'(A)') ' '//trim(it)//' ?'
         call deck_read('R', trim(it))
         wm_T(n, iw) = dk_vr(1)
         write(6,*) wm_T(n, iw)
         it = 'phase ('//trim(fmt_int(n))//')'
         write(6,'(A)') ' '//trim(it)//' ?'
         call deck_read('R', trim(it))
         wm_ph(n, iw) = dk_vr(1)
         write(6,*) wm_ph(n, iw)
         it = 'start time t_w('//trim(fmt_int(n))//')'
         write(6,'(A)') ' '//trim(it)//' ?'
         call deck_read('R', trim(it))
         wm_t0(n, iw) = dk_vr(1)
         write(6,*) wm_t0(n, iw)
         if (n .eq. 1) lt1 = dk_ln(1)
      end do
c     the first wavemaker, the only one that moves (moving-boundaries.md
c     9 items 1, 2): a piston with several frequencies starts its index
c     at T(0) = 0 and gives NaN positions unless t_w(1) < 0
      if (iw .eq. 1 .and. itype .eq. 1 .and. wm_nf(iw) .gt. 1 .and.
     &     .not. (wm_t0(1, iw) .lt. 0.)) call gen_fail(lt1,
     &     'start time t_w(1)', trim(fmt_real(wm_t0(1, iw)))//
     &     ': a piston with several frequencies needs a first start'//
     &     ' time below 0 (the legacy solver gives NaN paddle'//
     &     ' positions otherwise, spec moving-boundaries.md 9'//
     &     ' item 1)')
      wm_xs(iw) = wm_str(iw)/2.

      gen_item = 'wavemaker'
      ia = np + 1
      if (IBC .ne. 1) then
         do k = nint(Z1/dz), nint(Z2/dz)
            zz = k*dz
            if (zz .gt. Z1) then
               x_stale = paddle_x_2D(iw, zz)
               call add_particle(x_stale, zz)
            endif
            if ((k+0.5)*dz .le. Z2)
     &           call add_particle(x_stale + dx/2., (k+0.5)*dz)
         end do
      else
         do k = nint(Z1/dz), nint(Z2/dz)
            zz = k*dz
            call add_particle(paddle_x_2D(iw, zz), zz)
         end do
         call link_chain_2D(ia, np, -1)
      endif
      wm_i1(iw) = ia
      wm_i2(iw) = np
      write(6,*) ' wavemaker particles ', ia, ' to ', np
      end
