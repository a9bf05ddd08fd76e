c     poute_2D -- writes one particle snapshot: PART_<ngrab> (ikind 1),
c     DETPART_<ngrabdet> (ikind 2) or EPART (ikind 3), np lines
c     7E16.8 of x, z, u, w, rho, p, m; appends the DT line (DT is
c     created by SPHYSICS_2D); rewrites Floating_Bodies.RESTART; with
c     i_vort = 1 writes VORT_<ngrab> for PART snapshots (for DETPART
c     and EPART the legacy's stray copies, riemann-and-corrections.md
c     10); with Micro-SPH options the side file of poute_microsph_2D.
c     Floating_Bodies.RESTART holds the flag, nbfm and the bodies'
c     current state (centres in the XZ kind).
c     Spec file-formats.md 3.1-3.3, 3.6; floating-bodies.md 7.
      subroutine poute_2D(ikind)
      include 'common.2D'
      integer ikind
      integer i, iu, k
      character*40 fname
      integer n

c     the 4-digit names are used up: stop before a PART_**** (issue 17)
      n = 0
      if (ikind .eq. 1) n = ngrab
      if (ikind .eq. 2) n = ngrabdet
      if (n .gt. 9999) then
         if (ikind .eq. 1) write(0, 100) 'PART', n, itime, time, 32
         if (ikind .eq. 2) write(0, 100) 'DETPART', n, itime, time, 34
         call exit(1)
      endif
  100 format(' SPHYSICS_2D: ', a, ': snapshot ', i0, ' at step ', i0,
     &     ', time ', g14.7, ' s: the 4-digit names stop at 9999; the',
     &     ' run stops (the earlier snapshots are kept; raise the',
     &     ' output interval, INDAT line ', i0, ')')

      if (ikind .eq. 1) then
         write(fname, '(a,i4.4)') 'PART_', ngrab
      else if (ikind .eq. 2) then
         write(fname, '(a,i4.4)') 'DETPART_', ngrabdet
      else
         fname = 'EPART'
      endif
      if (ikind .ne. 3) write(6, *) fname

      iu = 23
      open(iu, file = fname, status = 'replace')
      if (iRiemannSolver .eq. 1) then
c        conservative formulation: the integrated mass M in column 7
c        (riemann-and-corrections.md 7.9)
         do i = 1, np
            write(iu, '(7e16.8)') xp(i), zp(i), up(i), wp(i), rhop(i),
     &           p(i), rhoVol(i)
         enddo
      else
         do i = 1, np
            write(iu, '(7e16.8)') xp(i), zp(i), up(i), wp(i), rhop(i),
     &           p(i), pm(i)
         enddo
      endif
      close(iu)

      open(iu, file = 'DT', status = 'old', position = 'append')
      write(iu, *) time, dt1, dt2, dtnew
      close(iu)

      if (i_vort .eq. 1) then
c        the legacy writes the vorticity of a DETPART to the open
c        MovingBodyHistory.out and of EPART to fort.34 (the unit after
c        the snapshot's; riemann-and-corrections.md 10, 11 item 12)
         if (ikind .eq. 1) then
            write(fname, '(a,i4.4)') 'VORT_', ngrab
            open(iu, file = fname, status = 'replace')
         else if (ikind .eq. 2) then
            open(iu, file = 'MovingBodyHistory.out', status = 'old',
     &           position = 'append')
         else
            open(iu, file = 'fort.34', status = 'replace')
         endif
         do i = 1, nb
            write(iu, '(e16.8)') 0.
         enddo
         do i = nb + 1, np
            write(iu, '(e16.8)') vort_a(i) - vort_b(i)
         enddo
         close(iu)
      endif

      if (i_microsph .eq. 1) call poute_microsph_2D(ikind)

      open(iu, file = 'Floating_Bodies.RESTART', status = 'replace')
      write(iu, *) iopt_FloatingBodies
      write(iu, *) nbfm
      do k = 1, num_FB
         write(iu, *) k
         write(iu, *) FB_M(k)
         write(iu, *) FB_I(k)
         write(iu, *) FB_Xdim(k), FB_Zdim(k)
         write(iu, *) FB_rho(k)
         write(iu, *) FB_sw(k)
         write(iu, *) FB_mu(k)
         write(iu, *) FB_Xc(k), FB_Zc(k)
         write(iu, *) FB_U(k), FB_W(k), FB_Omega(k)
         write(iu, *) nb_FB(k)
      enddo
      close(iu)

      write(6, *) 'In poute_2D, itime = ', itime
      write(6, *) 'time, dt ', time, dt, ' ok'
      end
