c     dump_state_2D -- debugging aid: if step itime is listed in
c     MSPH_DUMP_STEPS, writes the particle state to
c     dump_step<itime><suffix>.txt, suffix '' (iwhich 0), '_prefilter'
c     (1) or '_postfilter' (2): index, x, z, u, w, rho, p and, for
c     fluid and floating-body particles, the first-stage ax, az,
c     drho/dt.
      subroutine dump_state_2D(iwhich)
      include 'common.2D'
      integer iwhich
      character*64 fname
      character*12 suffix
      integer i, k, iwant

      iwant = 0
      do k = 1, ndump
         if (idump_steps(k) .eq. itime) iwant = 1
      enddo
      if (iwant .eq. 0) return
      suffix = ' '
      if (iwhich .eq. 1) suffix = '_prefilter'
      if (iwhich .eq. 2) suffix = '_postfilter'
      write(fname, '(a,i4.4,a,a)') 'dump_step', itime, trim(suffix),
     &     '.txt'
      open(24, file = fname, status = 'replace')
      write(24, '(a)') '# i x z u w rho p ax az drhodt'
      do i = 1, np
         if (kind_p .eq. 8) then
            write(24, 101, advance = 'no') i, xp(i), zp(i)
         else
            write(24, 100, advance = 'no') i, xp(i), zp(i)
         endif
         if (i .le. nb .and. (num_FB .eq. 0 .or. i .le. nbfm)) then
            write(24, 102) up(i), wp(i), rhop(i), p(i)
         else
            write(24, 102) up(i), wp(i), rhop(i), p(i), ax_dump(i),
     &           az_dump(i), ar_dump(i)
         endif
      enddo
      close(24)
  100 format(i6, 2(1pe17.8e3))
  101 format(i6, 2(1pe26.16e3))
  102 format(7(1pe17.8e3))
      end
