c     read_bodies_2D -- the floating bodies: reads Floating_Bodies.txt
c     (a new run) or Floating_Bodies.RESTART (a restart with a positive
c     step counter): the flag, nbfm, then blocks of ten records (body
c     number, M, I, X_dim Z_dim, density, specific weight, mu, X_c Z_c,
c     U W Omega, last particle) until the end of the file.  Sets the
c     body state, the body of every boundary particle, the offsets of
c     the body particles from their centre (from the particle positions
c     already read), X_nF = Z_nF = 0 and the sliding-speed threshold.
c     Refuses more than 21 bodies, body numbers out of order, an
c     incomplete block and particle ranges outside nbf+1..nb.  Prints
c     the note: lines of the legacy behaviours the run exercises.
c     Spec floating-bodies.md 1, 7, 10; file-formats.md 2.7, 3.6, 4.6.
      subroutine read_bodies_2D
      include 'common.2D'
      character*24 fname
      character*256 line
      character*12 cnum
      integer nl, ios, k, kread, i, j, i1, nitem, idup
      real r3(3), rx
      logical restart

c     Riemann solvers with bodies (issue 14): the conservative variant
c     (floating-bodies.md 3.4) runs; the non-conservative one is
c     refused (no reference run exercises it)
      if (iRiemannSolver .eq. 2) call error_2D('INDAT', 41,
     &     'iRiemannSolver', 'the non-conservative Riemann solver'//
     &     ' with floating bodies is not supported')
      restart = itime .gt. 0
      if (restart) then
         fname = 'Floating_Bodies.RESTART'
      else
         fname = 'Floating_Bodies.txt'
      endif
      open(17, file = fname, status = 'old', iostat = ios)
      if (ios .ne. 0) call error_2D(fname, 0, fname,
     &     'cannot open the file (the floating-body state of the'//
     &     ' restart, written by the previous run)')
      nl = 0
      call read_int_2D(17, fname, nl, 'floating-body flag',
     &     iopt_FloatingBodies)
      if (iopt_FloatingBodies .ne. 1) call error_2D(fname, nl,
     &     'floating-body flag', 'must be 1 (Floating_Bodies.txt'//
     &     ' line 1 is 1)')
      call read_int_2D(17, fname, nl, 'nbfm', nbfm)
      if (nbfm .lt. nbf .or. nbfm .ge. nb) call error_2D(fname, nl,
     &     'nbfm', 'must lie in nbf..nb-1 (INDAT lines 27, 28)')

      do i = 0, nb
         ibody(i) = 0
         FB_xi(i) = 0.
         FB_zi(i) = 0.
      enddo
      num_FB = 0
      nb_FB(0) = nbfm
      do k = 0, nfb_max
         FB_XnF(k) = 0.
         FB_ZnF(k) = 0.
         FB_Fx(k) = 0.
         FB_Fz(k) = 0.
         FB_Xfric(k) = 0.
         FB_Zfric(k) = 0.
         n_fric(k) = 0
      enddo
      ht_FB = 0.

c     ---- blocks of ten records until the end of the file ----
   10 read(17, '(a)', iostat = ios) line
      if (ios .ne. 0) goto 90
      nl = nl + 1
      if (len_trim(line) .eq. 0) goto 10
      read(line, *, iostat = ios) kread
      if (ios .ne. 0) call error_2D(fname, nl, 'body number',
     &     'not an integer: "'//trim(line)//'"')
      k = num_FB + 1
      if (k .gt. nfb_max) call error_2D(fname, nl, 'body number',
     &     'more than 21 floating bodies (the legacy limit)')
      if (kread .ne. k) then
         write(cnum, '(i0)') k
         call error_2D(fname, nl, 'body number', 'must be '//
     &        trim(cnum)//' (bodies are numbered 1, 2, ... in file'//
     &        ' order; at most 21)')
      endif
      call read_real_2D(17, fname, nl, 'mass', FB_M(k))
      call read_real_2D(17, fname, nl, 'moment of inertia', FB_I(k))
      nitem = 2
      call fb_items
      FB_Xdim(k) = r3(1)
      FB_Zdim(k) = r3(2)
      call read_real_2D(17, fname, nl, 'density', FB_rho(k))
      call read_real_2D(17, fname, nl, 'specific weight', FB_sw(k))
      call read_real_2D(17, fname, nl, 'friction coefficient',
     &     FB_mu(k))
c     the centre in the XZ kind (the nearest double in double builds)
   20 read(17, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D(fname, nl + 1, 'X_c Z_c',
     &     'missing (the file ends inside a body block)')
      nl = nl + 1
      if (len_trim(line) .eq. 0) goto 20
      read(line, *, iostat = ios) FB_Xc(k), FB_Zc(k)
      if (ios .ne. 0) call error_2D(fname, nl, 'X_c Z_c',
     &     'not two numbers: "'//trim(line)//'"')
      nitem = 3
      call fb_items
      FB_U(k) = r3(1)
      FB_W(k) = r3(2)
      FB_Omega(k) = r3(3)
      call read_int_2D(17, fname, nl, 'last particle of the body',
     &     nb_FB(k))
      if (nb_FB(k) .le. nb_FB(k - 1) .or. nb_FB(k) .gt. nb)
     &     call error_2D(fname, nl, 'last particle of the body',
     &     'the body''s particles must lie after the previous body''s'//
     &     ' (or nbfm) and end at nb or before (INDAT line 27)')
      if (FB_M(k) .le. 0. .or. FB_I(k) .le. 0.) call error_2D(fname,
     &     nl, 'mass, moment of inertia', 'must be positive')
      num_FB = k
      goto 10
   90 close(17)
      if (num_FB .eq. 0) call error_2D(fname, nl + 1, 'body number',
     &     'missing: the flag is 1 but the file holds no body')

c     ---- body of each particle, offsets from the centre (1) ----
      do k = 1, num_FB
         do i = nb_FB(k - 1) + 1, nb_FB(k)
            ibody(i) = k
            FB_xi(i) = xp(i) - FB_Xc(k)
            FB_zi(i) = zp(i) - FB_Zc(k)
         enddo
      enddo
      upar_max = cs0*1.e-4
      oupar_max = 1./upar_max

c     ---- refusals ----
      if (IBC .eq. 1 .and. i_periodicOBs(1) .eq. 1) call error_2D(
     &     'INDAT', 6, 'i_periodicOBs(1)', 'x-periodic floating'//
     &     ' bodies with repulsive boundaries are not supported (the'//
     &     ' wrapped normals of floating-bodies.md 5 step 13 are not'//
     &     ' described exactly)')

c     ---- legacy behaviours reproduced (10) ----
      if (i_algorithm .ne. 2) then
         if (.not. restart) write(6, '(a)') 'note: floating bodies:'//
     &        ' the bodies do not move in step 1 of a new run'//
     &        ' (floating-bodies.md 6, 10 item 1)'
         write(6, '(a)') 'note: floating bodies: body particles are'//
     &        ' moved with their own velocities, the bodies are not'//
     &        ' kept rigid (floating-bodies.md 5, 10 item 10)'
      else
         write(6, '(a)') 'note: floating bodies: with Verlet the'//
     &        ' half step is never set, the bodies stay frozen with'//
     &        ' their initial velocities (floating-bodies.md 8, 10'//
     &        ' item 8)'
      endif
      rx = 0.
      do k = 1, num_FB
         if (FB_Omega(k) .ne. 0.) rx = 1.
      enddo
      if (rx .ne. 0. .and. .not. restart) write(6, '(a)')
     &     'note: floating bodies: the solver applies Omega'//
     &     ' clockwise, the generator anticlockwise'//
     &     ' (floating-bodies.md 1, 5, 10 item 2)'
      if (IBC .eq. 2) then
         write(6, '(a)') 'note: floating bodies: the body force'//
     &        ' mixes pressure forces and per-unit-mass viscous terms'//
     &        ' (floating-bodies.md 3.2, 10 item 3)'
      else
         write(6, '(a)') 'note: floating bodies: the wall force of'//
     &        ' floating-body builds has the lattice factor and'//
     &        ' another rounding, also for fluid-wall pairs'//
     &        ' (floating-bodies.md 4.3, 10 item 4)'
         write(6, '(a)') 'note: floating bodies: fluid pairs use m_j'//
     &        ' in the XSPH of j (neighbour visits) and T_j in the'//
     &        ' energy of i (self visits) (floating-bodies.md 3.3, 10'//
     &        ' item 5)'
         write(6, '(a)') 'note: floating bodies: contact forces are'//
     &        ' scaled by the partner''s mass, friction per unit mass'//
     &        ' then by the partner''s mass (floating-bodies.md 4.4,'//
     &        ' 10 item 6)'
         write(6, '(a)') 'note: floating bodies: without friction'//
     &        ' contacts X_nF, Z_nF count gravity twice'//
     &        ' (floating-bodies.md 5 step 7, 10 item 7)'
      endif
      idup = 0
      do k = 1, num_FB
         do i = nb_FB(k - 1) + 1, nb_FB(k)
            do j = i + 1, nb_FB(k)
               if (abs(xp(i) - xp(j)) .lt. 1.e-4*dx .and.
     &             abs(zp(i) - zp(j)) .lt. 1.e-4*dx) idup = idup + 1
            enddo
         enddo
      enddo
      if (idup .gt. 0) write(6, '(a, i0, a)') 'note: floating bodies: ',
     &     idup, ' duplicated corner particles of square bodies'//
     &     ' (floating-bodies.md 10 item 12)'
      if (restart) write(6, '(a)') 'note: floating bodies: the'//
     &     ' restart takes the bodies from Floating_Bodies.RESTART,'//
     &     ' last written with the final EPART, and the particles'//
     &     ' from the last PART (floating-bodies.md 7, 10 item 13a)'
      return

      contains
c     the next non-blank record of nitem reals into r3
      subroutine fb_items
   30 read(17, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D(fname, nl + 1, 'body record',
     &     'missing (the file ends inside a body block)')
      nl = nl + 1
      if (len_trim(line) .eq. 0) goto 30
      read(line, *, iostat = ios) (r3(i1), i1 = 1, nitem)
      if (ios .ne. 0) call error_2D(fname, nl, 'body record',
     &     'not readable: "'//trim(line)//'"')
      end subroutine fb_items
      end
