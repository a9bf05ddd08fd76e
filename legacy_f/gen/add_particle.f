      subroutine add_particle(x, z)
c     ------------------------------------------------------------------
c     Appends particle np+1 at (x, z) with zero velocity.  The solver
c     refuses np >= 100000 (file-formats.md 2.1), so does this; the
c     message names the answer being generated (gen_item, gen_line).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision x, z

      if (np+1 .ge. npar_max) call gen_fail(gen_line,
     &     trim(gen_item), 'the particles of this answer make np '//
     &     'reach '//
     &     trim(fmt_int(npar_max))//' particles; the solver '//
     &     'needs np < '//trim(fmt_int(npar_max)))
      np = np + 1
      xp(np) = x
      zp(np) = z
      up(np) = 0.
      wp(np) = 0.
      rhop(np) = rho0
      pp(np) = 0.
      pm(np) = 0.
      iprev(np) = np
      inext(np) = np
      end
