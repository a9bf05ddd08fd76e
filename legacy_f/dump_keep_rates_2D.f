c     dump_keep_rates_2D -- debugging aid: keeps the rates of the first
c     force evaluation of a step (acceleration without gravity, density
c     rate) for dump_state_2D, also of floating-body particles
c     (their pair sums).
      subroutine dump_keep_rates_2D
      include 'common.2D'
      integer i

      do i = nbfm + 1, np
         ax_dump(i) = ax(i)
         az_dump(i) = az(i)
         ar_dump(i) = ar(i)
      enddo
      end
