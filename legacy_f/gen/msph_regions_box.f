      subroutine msph_regions_box
c     ------------------------------------------------------------------
c     Micro-SPH block: every region must lie inside the box [0, LX] x
c     [0, LZ] of the box-size answer (single precision): a rectangle
c     with 0 <= XMIN, XMAX <= LX, 0 <= ZMIN, ZMAX <= LZ, a disc with
c     XC - R >= 0, XC + R <= LX, ZC - R >= 0, ZC + R <= LZ.  Called by
c     box_2D once the box size is read; the error names the region's
c     line.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k
      real x1, x2, z1, z2
      logical inside
      character*16 what

      do k = 1, ms_nreg
         if (ms_rkind(k) .eq. 1) then
            x1 = ms_rval(1, k)
            x2 = ms_rval(2, k)
            z1 = ms_rval(3, k)
            z2 = ms_rval(4, k)
            what = 'the rectangle'
         else
            x1 = ms_rval(1, k) - ms_rval(3, k)
            x2 = ms_rval(1, k) + ms_rval(3, k)
            z1 = ms_rval(2, k) - ms_rval(3, k)
            z2 = ms_rval(2, k) + ms_rval(3, k)
            what = 'the disc'
         endif
         inside = x1 .ge. 0. .and. x2 .le. vlx .and. z1 .ge. 0. .and.
     &        z2 .le. vlz
         if (.not. inside) call gen_fail(ms_rln(k), 'region',
     &        trim(what)//' x = '//trim(fmt_real(x1))//' .. '//
     &        trim(fmt_real(x2))//', z = '//trim(fmt_real(z1))//' .. '//
     &        trim(fmt_real(z2))//' is not inside the box 0 .. LX = '//
     &        trim(fmt_real(vlx))//', 0 .. LZ = '//trim(fmt_real(vlz))//
     &        ' (box size on line '//trim(fmt_int(ln_box))//')')
      end do
      end
