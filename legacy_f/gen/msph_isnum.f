      logical function msph_isnum(tok)
c     ------------------------------------------------------------------
c     Micro-SPH block: .true. when the field tok (no separators) is a
c     value rather than comment text: a real that gfortran's
c     list-directed READ accepts (non-finite ones included), or a field
c     of the form r*... with r made of 1 to 9 digits (a repeat count).
c     Fields longer than 256 characters are not values, nor is a '/'
c     (for READ it would end the input without a value).
c     ------------------------------------------------------------------
      implicit none
      character*(*) tok
      character*256 val
      integer ip, j, ios
      real rval

      msph_isnum = .false.
      if (len(tok) .lt. 1 .or. len(tok) .gt. len(val)) return
      if (index(tok, '/') .gt. 0) return
      ip = index(tok, '*')
      if (ip .gt. 0) then
         if (ip .eq. 1 .or. ip .gt. 10) return
         do j = 1, ip-1
            if (llt(tok(j:j),'0') .or. lgt(tok(j:j),'9')) return
         end do
         msph_isnum = .true.
         return
      endif
      val = tok
      read(val, *, iostat=ios) rval
      msph_isnum = ios .eq. 0
      end
