      subroutine msph_phase_vals(item, v, nv, strict)
c     ------------------------------------------------------------------
c     Micro-SPH block: the values of a keyword that takes one value or
c     one per phase (beta, viscosity, rho0; docs/microsph.md,
c     "Keywords"): 1 to ms_nphmax REAL*4 values (msph_vals) into
c     v(1..nv), each >= 0, or > 0 when strict; a value out of range
c     stops the generator naming the keyword and the value's position.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) item
      real v(*)
      integer nv, k
      logical strict, bad

      call msph_vals('R', 1, ms_nphmax, item, nv)
      do k = 1, nv
         v(k) = dk_vr(k)
         if (strict) then
            bad = v(k) .le. 0.
         else
            bad = v(k) .lt. 0.
         endif
         if (bad .and. strict) call gen_fail(dk_lineno, item,
     &        'value '//trim(fmt_int(k))//' = '//
     &        trim(fmt_real(v(k)))//' must be > 0')
         if (bad) call gen_fail(dk_lineno, item,
     &        'value '//trim(fmt_int(k))//' = '//
     &        trim(fmt_real(v(k)))//' must be >= 0')
      end do
      return
      end
