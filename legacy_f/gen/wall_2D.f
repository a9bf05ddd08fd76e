      subroutine wall_2D
c     ------------------------------------------------------------------
c     Interior wall of the BOX (spec deck-format.md 4.1, moving-
c     boundaries.md 8.1): X_w, Z_w (double); rows k = nint(round32(X_w
c     tan(beta))/dz) .. nint(Z_w/dz): the point (X_w, k dz), then the
c     companion (X_w + dx/2, (k + 1/2) dz) if (k + 1/2) dz <= Z_w.  The
c     same layout for both BCs; with Monaghan BC the wall gets the
c     default sequential links (links_default_2D).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      double precision Xw, Zw
      integer k, k1, k2, ia

      it = 'interior wall x position'
      write(6,'(A)') ' Wall x position Xwall ?'
      call deck_read('D', trim(it))
      Xw = dk_vd(1)
      write(6,*) Xw
      gen_line = dk_ln(1)
      if (Xw .lt. 0.d0 .or. Xw .gt. ncx*dx) call gen_fail(dk_ln(1),
     &     trim(it), 'the wall lies outside the box')
      it = 'interior wall height'
      write(6,'(A)') ' Wall height Zwall ?'
      call deck_read('D', trim(it))
      Zw = dk_vd(1)
      write(6,*) Zw
      if (abs(Zw/dz) .gt. 1.d6) call gen_fail(dk_ln(1), trim(it),
     &     'the wall is more than 1e6 spacings high')
      gen_item = 'interior wall'
      k1 = nint(real(Xw*tan_beta, 4)/dz)
      k2 = nint(Zw/dz)
      ia = np + 1
      do k = k1, k2
         call add_particle(Xw, k*dz)
         if (IBC .eq. 1) iprev(np) = 0
         if ((k+0.5)*dz .le. Zw) then
            call add_particle(Xw + dx/2., (k+0.5)*dz)
            if (IBC .eq. 1) iprev(np) = 0
         endif
      end do
      write(6,*) ' wall particles ', ia, ' to ', np
      end
