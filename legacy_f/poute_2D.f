c     poute_2D -- writes one particle snapshot: PART_<ngrab> (ikind 1),
c     DETPART_<ngrabdet> (ikind 2) or EPART (ikind 3), np lines
c     7E16.8 of x, z, u, w, rho, p, m; appends the DT line (DT is
c     created by SPHYSICS_2D); rewrites Floating_Bodies.RESTART; with
c     i_vort = 1 writes VORT_<ngrab> for PART snapshots; with Micro-SPH
c     options the side file of poute_microsph_2D.
c     Floating_Bodies.RESTART holds the flag, nbfm and the bodies'
c     current state (centres in the XZ kind).
c     Spec file-formats.md 3.1-3.3, 3.6; floating-bodies.md 7.
      subroutine poute_2D(ikind)
      include 'common.2D'
      integer ikind
      integer i, iu, k
      character*40 fname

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

      if (ikind .eq. 1 .and. i_vort .eq. 1) then
         write(fname, '(a,i4.4)') 'VORT_', ngrab
         open(iu, file = fname, status = 'replace')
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
