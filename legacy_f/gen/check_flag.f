      subroutine check_flag(iflag, iline, item)
c     ------------------------------------------------------------------
c     A yes/no answer other than 0 or 1 is taken as "no", as by the
c     legacy (spec deck-format.md 1: flags are compared with 1); a note
c     says so.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iflag, iline
      character*(*) item

      if (iflag .ne. 0 .and. iflag .ne. 1)
     &     write(6,'(A,I0,A)') ' note: deck line ', iline, ': '//item//
     &     ': answer '//trim(fmt_int(iflag))//' taken as 0 (no)'
      end
