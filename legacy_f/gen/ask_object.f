      subroutine ask_object(item, prompt, iopt)
c     ------------------------------------------------------------------
c     "Add a floating body?" question of the BOX and BEACH blocks.
c     Floating bodies are outside the legacy_f scope: the answer 1 is
c     refused; any other answer means "no", as in the legacy
c     (check_flag).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) item, prompt
      integer iopt

      write(6,'(A)') prompt
      call deck_read('I', item)
      iopt = dk_vi(1)
      write(6,*) iopt
      if (iopt .eq. 1) call gen_fail(dk_ln(1), item, 'answer 1 is '//
     &     'not supported by legacy_f (no interior walls, obstacles, '//
     &     'wavemakers, gates or floating bodies); answer 0')
      call check_flag(iopt, dk_ln(1), item)
      end
