      subroutine ask_object(item, prompt, iopt)
c     ------------------------------------------------------------------
c     "Add a floating body?" question of the BOX and BEACH blocks
c     (spec deck-format.md 3.1 B9, 3.2 C11) and its loop: while the
c     answer is 1, one floating-body sub-block (floating_body_2D,
c     deck-format.md 4.6), then "another floating body?".  Any answer
c     other than 1 means "no" (check_flag).  The legacy limit of 40
c     bodies is a stop (deck-format.md 8), refused at the answer that
c     asks for the 41st body.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) item, prompt
      integer iopt, ians

      write(6,'(A)') prompt
      call deck_read('I', item)
      iopt = dk_vi(1)
      write(6,*) iopt
      call check_flag(iopt, dk_ln(1), item)
      ians = iopt
      do while (ians .eq. 1)
         if (nfb .ge. maxfb) call gen_fail(dk_ln(1),
     &        'add another floating body', 'a body number '//
     &        trim(fmt_int(maxfb+1))//': the legacy generator '//
     &        'stops for more than '//trim(fmt_int(maxfb))//
     &        ' floating bodies (spec deck-format.md 4.6, 8)')
         call floating_body_2D
         write(6,'(A)') ' Add another floating body (1 = yes) ?'
         call deck_read('I', 'add another floating body')
         ians = dk_vi(1)
         write(6,*) ians
         call check_flag(ians, dk_ln(1), 'add another floating body')
      end do
      end
