      subroutine notes_bodies_2D
c     ------------------------------------------------------------------
c     One note line on the log for each legacy behaviour of the
c     floating-body and wedge family that the generated files contain
c     (spec floating-bodies.md 10): the generator's anticlockwise
c     Omega in the IPART velocities against the solver's clockwise one
c     (item 2, when a body has Omega /= 0), the duplicated corner
c     particles of every body (item 12), more bodies than the 21 the
c     solver reads (deck-format.md 4.6), the wedge's motion file and
c     its last velocity (item 9), and the Monaghan wedge's top-face
c     links (particle-generation.md 4); the moment of inertia of an
c     Antifer body, which is not the legacy's.  Called once every particle
c     is placed, before the files are written.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer k, kom

      kom = 0
      do k = nfb, 1, -1
         if (fb_Om(k) .ne. 0.) kom = k
      end do
      if (kom .gt. 0) write(6,'(A)') ' note: floating body '//
     &     trim(fmt_int(kom))//': Omega = '//
     &     trim(fmt_real(fb_Om(kom)))//' is applied anticlockwise '//
     &     'to the IPART velocities (u = U - Omega (z - Z_c), '//
     &     'w = W + Omega (x - X_c)) but the solver turns the body '//
     &     'clockwise '//
     &     'with the same number (spec floating-bodies.md 10 item 2)'
      do k = 1, nfb
         if (fb_type(k) .eq. 2) write(6,'(A)') ' note: floating '//
     &        'body '//trim(fmt_int(k))//' (Antifer): its moment of '//
     &        'inertia I = '//trim(fmt_real(fb_I(k)))//' (line 5 of '//
     &        'its block in Floating_Bodies.txt) follows the formula '//
     &        'of spec deck-format.md 5, which does not give the '//
     &        'legacy''s value (G17: 3.08613801 where it gives '//
     &        '1.50922847); every other number and particle is the '//
     &        'legacy''s (docs/fidelity.md, issue 13)'
      end do
      if (nfb .gt. 0) write(6,'(A)') ' note: every floating body '//
     &     'has its corner particles twice, the start corner only '//
     &     'nearly coincident (spec floating-bodies.md 10 item 12)'
      if (nfb .gt. 21) write(6,'(A)') ' note: '//
     &     trim(fmt_int(nfb))//' floating bodies: the solver reads '//
     &     'at most 21 and stops at start-up (spec deck-format.md 4.6)'
      if (iopt_RaichlenWedge .eq. 1) write(6,'(A)') ' note: the '//
     &     'solver moves the wedge with Benchmark_4_run30.txt, which '//
     &     'the run folder must hold, and the wedge keeps its last '//
     &     'velocity after the table ends (spec floating-bodies.md '//
     &     '10 item 9)'
      if (iopt_RaichlenWedge .eq. 1 .and. IBC .eq. 1)
     &     write(6,'(A)') ' note: Monaghan wedge: every top-face '//
     &     'particle is linked to n-1 and n+1, the last one ('//
     &     trim(fmt_int(wd_i2))//') to the particle created after '//
     &     'the wedge (spec particle-generation.md 4)'
      end
