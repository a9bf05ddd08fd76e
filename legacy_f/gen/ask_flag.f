      subroutine ask_flag(item, prompt, iopt)
c     ------------------------------------------------------------------
c     A yes/no question of the object loops ("add a wall?", "another
c     wall?" ...): 1 = yes, any other answer means no (check_flag).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) item, prompt
      integer iopt

      write(6,'(A)') prompt
      call deck_read('I', item)
      iopt = dk_vi(1)
      write(6,*) iopt
      call check_flag(iopt, dk_ln(1), item)
      end
