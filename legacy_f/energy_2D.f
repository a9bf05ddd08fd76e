c     energy_2D -- one ENERGY record: time, then kinetic, potential
c     (g = 9.81, from z = 0) and thermal energy of the fluid particles,
c     then the same three sums over the boundary particles
c     nstart..nb.  Single-precision sums in index order.  The record
c     is appended to ENERGY (which SPHYSICS_2D creates empty at start),
c     so that the routine is self-contained.
c     Spec algorithm.md 17.16, file-formats.md 3.4.
      subroutine energy_2D
      include 'common.2D'
      integer i, iunit
      real Ek_f, Ep_f, Et_f, Ek_b, Ep_b, Et_b, gg

      gg = 9.81
      Ek_b = 0.
      Ep_b = 0.
      Et_b = 0.
      do i = nstart, nb
         Ek_b = Ek_b + 0.5*pm(i)*(up(i)*up(i) + wp(i)*wp(i))
         Ep_b = Ep_b + gg*pm(i)*zp(i)
         Et_b = Et_b + TEp(i)*pm(i)
      enddo
      Ek_f = 0.
      Ep_f = 0.
      Et_f = 0.
      do i = nb + 1, np
         Ek_f = Ek_f + 0.5*pm(i)*(up(i)*up(i) + wp(i)*wp(i))
         Ep_f = Ep_f + gg*pm(i)*zp(i)
         Et_f = Et_f + TEp(i)*pm(i)
      enddo
      iunit = 22
      open(iunit, file = 'ENERGY', status = 'old', position = 'append')
      write(iunit, '(7e16.8)') time, Ek_f, Ep_f, Et_f, Ek_b, Ep_b, Et_b
      close(iunit)
      end
