      subroutine wedge_2D
c     ------------------------------------------------------------------
c     The sliding (Raichlen) wedge of the BEACH block (spec
c     deck-format.md 4.5; particles particle-generation.md 4, "Sliding
c     wedge"): block-top elevation above the still-water level,
c     specific weight (read, unused), length, height, width (width
c     unused) and, with Monaghan BC, the wedge spacing dxW, dzW
c     (Dalrymple: dx, dz).  Single helpers from tan(beta), the flat
c     length and h_SWL; the vertical face at X = (int(x1/dxW)+1) dxW,
c     then the top face at Z = (int(z_top/dzW)+1) dzW; Dalrymple adds
c     the companion (+dxW/2, +dzW/2) after every point.  Monaghan
c     links: the face a chain with self-linked ends, every top point
c     (n-1, n+1), the last one pointing at the next particle created
c     (the legacy's stale loop index).  The particle range wd_i1..
c     wd_i2 goes to Benchmark_4_initialPositions.dat, tan(beta) to
c     Tsunami_Landslide.txt (file-formats.md 2.6, 2.9).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      real delta, sw, blen, bhgt, bwid, xb, xs, ztop, x1, x2, z1
      double precision dxW, dzW, XF, ZT
      integer k, i, ia, ln

      it = 'wedge block-top elevation above SWL'
      write(6,'(A)') ' Elevation of the block top above the '//
     &     'still-water level ?'
      call deck_read('R', trim(it))
      delta = dk_vr(1)
      ln = dk_ln(1)
      write(6,*) delta
      it = 'wedge specific weight'
      write(6,'(A)') ' Specific weight of the wedge ?'
      call deck_read('R', trim(it))
      sw = dk_vr(1)
      write(6,*) sw
      it = 'wedge block length, height, width'
      write(6,'(A)') ' Block length, height, width ?'
      call deck_read('RRR', trim(it))
      blen = dk_vr(1)
      bhgt = dk_vr(2)
      bwid = dk_vr(3)
      write(6,*) blen, bhgt, bwid
      if (blen .le. 0. .or. bhgt .le. 0.) call gen_fail(dk_ln(1),
     &     trim(it), 'the block length and height must be > 0')
      if (IBC .eq. 1) then
         it = 'wedge spacing dxW, dzW'
         write(6,'(A)') ' Wedge particle spacing dxW, dzW ?'
         call deck_read('DD', trim(it))
         dxW = dk_vd(1)
         dzW = dk_vd(2)
         write(6,*) dxW, dzW
         if (dxW .le. 0.d0 .or. dzW .le. 0.d0) call gen_fail(dk_ln(1),
     &        trim(it), 'dxW and dzW must be > 0')
         if (vlx/dxW .gt. 1.d6 .or. vlz/dzW .gt. 1.d6)
     &        call gen_fail(dk_ln(1), trim(it), 'the wedge spacing '//
     &        'is far too small (more than 1e6 points per side)')
      else
         dxW = dx
         dzW = dz
      endif

c --- single helpers (particle-generation.md 4)
      xb = real((int(vlx1/dx) + 1)*dx, 4)
      xs = xb + h_SWL/tan_beta
      ztop = h_SWL + delta
      x1 = xs - (bhgt - delta)/tan_beta
      x2 = x1 + blen
      z1 = (x1 - xb)*tan_beta
      write(6,*) ' wedge: toe ', xb, ' shoreline ', xs
      write(6,*) ' wedge: x1, x2 ', x1, x2, ' z1, ztop ', z1, ztop
      if (x1 .lt. 0. .or. x2 .gt. vlx .or. z1 .lt. 0. .or.
     &     ztop .gt. vlz) call gen_fail(ln,
     &     'wedge block-top elevation above SWL', 'the wedge '//
     &     'x1 = '//trim(fmt_real(x1))//' .. x2 = '//
     &     trim(fmt_real(x2))//', z1 = '//trim(fmt_real(z1))//
     &     ' .. ztop = '//trim(fmt_real(ztop))//' does not lie '//
     &     'on the slope inside the domain')

      gen_item = 'sliding wedge'
      gen_line = ln
      wd_i1 = np + 1
c --- vertical face
      XF = real(int(x1/dxW) + 1)*dxW
      ia = np + 1
      do k = int(z1/dzW) + 1, int(ztop/dzW) + 1
         call add_particle(XF, k*dzW)
         if (IBC .ne. 1) call add_particle(XF + dxW/2., k*dzW + dzW/2.)
      end do
      if (IBC .eq. 1) call link_chain_2D(ia, np, 1)
c --- top face
      ZT = (int(ztop/dzW) + 1)*dzW
      do i = int(x1/dxW) + 1, int(x2/dxW) + 1
         call add_particle(i*dxW, ZT)
         if (IBC .eq. 1) then
            iprev(np) = np - 1
            inext(np) = np + 1
         else
            call add_particle(i*dxW + dxW/2., ZT + dzW/2.)
         endif
      end do
      wd_i2 = np
      tan_wedge = tan_beta
      wd_x1 = x1
      wd_x2 = x2
      wd_zt = ztop
      write(6,*) ' wedge particles ', wd_i1, ' to ', wd_i2
      end
