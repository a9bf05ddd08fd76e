c     color_index -- the phase of every particle at start-up (thesis
c     Appendix A; spec microsph.md 1): 0 for boundary particles; a fluid
c     particle takes the phase of the last region (rectangle or circle,
c     inclusive) that contains it, phase 1 outside every region.  On a
c     restart the phases are read back from CPART_<ngrab> (which must
c     exist: the regions no longer describe moved particles).  A phase
c     without any fluid particle is refused, naming its MICROSPH line.
      subroutine color_index
      include 'common.2D'
      integer i, k, ios, icount(nphase_max), ip
      real(kind_p) dxr, dzr
      character*40 fname
      character*12 cnum

      do i = 1, nb
         iphase(i) = 0
      enddo
      if (itime .gt. 0) then
         write(fname, '(a,i4.4)') 'CPART_', ngrab
         open(16, file = fname, status = 'old', iostat = ios)
         if (ios .ne. 0) call error_2D(trim(fname), 0, 'phases',
     &        'cannot open the file, needed to restart a Micro-SPH run')
         do i = 1, np
            read(16, '(i3)', iostat = ios) iphase(i)
            if (ios .ne. 0 .or. iphase(i) .lt. 0 .or.
     &          iphase(i) .gt. nphase)
     &           call error_2D(trim(fname), i, 'phase',
     &           'missing or out of range')
         enddo
         close(16)
         return
      endif
      do i = nb + 1, np
         ip = 1
         do k = 1, nregion
            if (iregion_kind(k) .eq. 1) then
               if (xp(i) .ge. region_val(1, k) .and.
     &             xp(i) .le. region_val(2, k) .and.
     &             zp(i) .ge. region_val(3, k) .and.
     &             zp(i) .le. region_val(4, k)) ip = iregion_phase(k)
            else
               dxr = xp(i) - region_val(1, k)
               dzr = zp(i) - region_val(2, k)
               if (dxr*dxr + dzr*dzr .le. region_val(3, k)**2)
     &              ip = iregion_phase(k)
            endif
         enddo
         iphase(i) = ip
      enddo
      do k = 1, nphase
         icount(k) = 0
      enddo
      do i = nb + 1, np
         icount(iphase(i)) = icount(iphase(i)) + 1
      enddo
      do k = 1, nphase
         if (icount(k) .eq. 0) then
            write(cnum, '(i0)') k
            ip = 0
            do i = 1, nregion
               if (iregion_phase(i) .eq. k .and. ip .eq. 0)
     &              ip = iregion_line(i)
            enddo
            call error_2D('MICROSPH', ip, 'phase '//trim(cnum),
     &           'no fluid particle is in this phase (regions)')
         endif
      enddo
      end
