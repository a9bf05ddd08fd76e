      subroutine fill_drop_2D
c     ------------------------------------------------------------------
c     Initial configuration 3: circular drop (particle-generation.md
c     5.1).  Over i = nint((Xc-R)/dx)..nint((Xc+R)/dx) (outer loop) and
c     k = nint((Zc-R)/dz)..nint((Zc+R)/dz): the point ((i+1/2)dx,
c     (k+1/2)dz) if it is within R of the centre; with BCC also the
c     point ((i+1)dx, (k+1)dz) without distance test.  All get the
c     typed velocity and the hydrostatic state below
c     nint((Zc+R)/dz)*dz.  The Micro-SPH fluid_offset and cylinders
c     apply (add_fluid).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      double precision Xc, Zc, R, x, z, Zs
      real ud, wd
      integer i, k, ia, ie, ka, ke, nstart, lnr
      logical kept

      it = 'drop centre Xc, Zc'
      write(6,'(A)') ' Centre of the drop Xc, Zc ?'
      call deck_read('DD', trim(it))
      Xc = dk_vd(1)
      Zc = dk_vd(2)
      write(6,*) Xc, Zc
      it = 'drop radius'
      write(6,'(A)') ' Radius of the drop ?'
      call deck_read('D', trim(it))
      R = dk_vd(1)
      lnr = dk_ln(1)
      write(6,*) R
      if (R .le. 0.d0) call gen_fail(dk_ln(1), trim(it),
     &     'the radius must be > 0')
      if (abs(Xc/dx) + R/dx .gt. 1.d6 .or.
     &    abs(Zc/dz) + R/dz .gt. 1.d6)
     &     call gen_fail(dk_ln(1), trim(it), 'the drop is more than '//
     &     '1e6 spacings wide or away from the origin')
      it = 'drop velocity u, w'
      write(6,'(A)') ' Velocity of the drop u, w ?'
      call deck_read('RR', trim(it))
      ud = dk_vr(1)
      wd = dk_vr(2)
      write(6,*) ud, wd

      gen_item = 'drop radius'
      gen_line = lnr
      ia = nint((Xc-R)/dx)
      ie = nint((Xc+R)/dx)
      ka = nint((Zc-R)/dz)
      ke = nint((Zc+R)/dz)
      Zs = ke*dz
      nstart = np
      do i = ia, ie
         do k = ka, ke
            x = (i+0.5)*dx
            z = (k+0.5)*dz
            if (sqrt((x-Xc)**2 + (z-Zc)**2) .le. R) then
               call add_fluid(x, z, kept)
               if (kept) then
                  up(np) = ud
                  wp(np) = wd
                  call hydrostatic_2D(z, Zs, rhop(np), pp(np), pm(np))
               endif
            endif
            if (lattice .eq. 2) then
               x = (i+1)*dx
               z = (k+1)*dz
               call add_fluid(x, z, kept)
               if (kept) then
                  up(np) = ud
                  wp(np) = wd
                  call hydrostatic_2D(z, Zs, rhop(np), pp(np), pm(np))
               endif
            endif
         end do
      end do
      write(6,*) ' drop: ', np-nstart, ' fluid particles'
      end
