      subroutine deck_nextline(item)
c     ------------------------------------------------------------------
c     Reads the next record (line) of the deck into dk_line.
c
c     The deck is read byte by byte from /dev/stdin as a stream, so
c     that a record ends at a line feed only, exactly as for gfortran's
c     list-directed READ from standard input (a CR, lone or before the
c     LF, stays in the record and is a separator there).  If
c     /dev/stdin cannot be opened, unit 5 is read with '(A)' instead
c     (then a lone CR also ends a record).  (Re-opening /dev/stdin reads
c     a redirected regular file from its start, which is what
c     "SPHYSICSgen_2D < deck" needs.)
c     Lines longer than len_dk characters are truncated (dk_trunc).
c     The end of the input is an error naming the answer being read,
c     except in the end-of-input mode of the Micro-SPH block (dk_eofok:
c     dk_eof is set and the current line is undefined).
c     Lines given back by msph_block (dk_replay > 0) are replayed first:
c     an empty line when dk_replay = 2, then the saved line dk_save.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*(*) item
      character*1 c
      character*256 rest
      character*80 hint
      integer ios, nc, iu, j
      logical got

      dk_eof = .false.
      if (dk_replay .gt. 0) then
         if (dk_replay .eq. 2) then
            dk_line = ' '
            dk_len = 0
            dk_trunc = .false.
         else
            dk_line = dk_save
            dk_len = dk_savlen
            dk_trunc = dk_savtr
         endif
         dk_replay = dk_replay - 1
         dk_lineno = dk_lineno + 1
         dk_pos = 1
         return
      endif

      iu = 9
      if (dk_mode .eq. 0) then
         open(iu, file='/dev/stdin', access='stream',
     &        form='unformatted', action='read', status='old',
     &        iostat=ios)
         if (ios .eq. 0) then
            dk_mode = 1
         else
            dk_mode = 2
         endif
      endif

c     hint for the end-of-input message: the previous record holds a CR
c     followed by more text (a deck with CR-only line ends is a single
c     record for gfortran)
      hint = ' '
      do j = 1, dk_len - 1
         if (dk_line(j:j) .eq. char(13) .and.
     &        dk_line(j+1:dk_len) .ne. ' ') hint = '; the deck seems '//
     &        'to use CR-only line ends: convert them to LF or CRLF'
      end do
      dk_line = ' '
      dk_trunc = .false.
      nc = 0
      if (dk_mode .eq. 1) then
         got = .false.
 10      continue
         read(iu, iostat=ios) c
         if (ios .eq. 0) then
            if (c .ne. char(10)) then
               got = .true.
               if (nc .lt. len_dk) then
                  nc = nc + 1
                  dk_line(nc:nc) = c
               else
                  dk_trunc = .true.
               endif
               goto 10
            endif
         else if (is_iostat_end(ios)) then
            if (.not. got .and. dk_eofok) then
               dk_eof = .true.
               return
            endif
            if (.not. got) call gen_fail(dk_lineno+1, item,
     &           'end of input: the deck ends before this answer '//
     &           '(missing line or truncated deck)'//trim(hint))
         else
            call gen_fail(dk_lineno+1, item,
     &           'the deck could not be read (I/O error)')
         endif
      else
         read(5,'(A)',advance='no',size=nc,iostat=ios) dk_line
         if (is_iostat_end(ios) .and. dk_eofok) then
            dk_eof = .true.
            return
         endif
         if (is_iostat_end(ios)) then
            call gen_fail(dk_lineno+1, item,
     &           'end of input: the deck ends before this answer '//
     &           '(missing line or truncated deck)'//trim(hint))
         else if (ios .ne. 0 .and. .not. is_iostat_eor(ios)) then
            call gen_fail(dk_lineno+1, item,
     &           'the deck could not be read (I/O error)')
         endif
         if (ios .eq. 0) then
c           the buffer is full: discard the rest of this record
            dk_trunc = .true.
 20         continue
            read(5,'(A)',advance='no',iostat=ios) rest
            if (ios .eq. 0) goto 20
         endif
      endif
      dk_lineno = dk_lineno + 1
      dk_len = nc
      dk_pos = 1
      end
