      logical function msph_eq(s, word)
c     ------------------------------------------------------------------
c     Micro-SPH block: .true. when the text s is the word, ignoring the
c     case of ASCII letters (on both sides).
c     ------------------------------------------------------------------
      implicit none
      character*(*) s, word
      integer j, ic, iw

      msph_eq = .false.
      if (len(s) .ne. len(word)) return
      do j = 1, len(s)
         ic = ichar(s(j:j))
         if (ic .ge. ichar('a') .and. ic .le. ichar('z')) ic = ic - 32
         iw = ichar(word(j:j))
         if (iw .ge. ichar('a') .and. iw .le. ichar('z')) iw = iw - 32
         if (ic .ne. iw) return
      end do
      msph_eq = .true.
      end
