      subroutine sort_keys(n, key, idx)
c     ------------------------------------------------------------------
c     Heap sort of key(1..n) (integer*8) in ascending order, carrying
c     idx along.
c     ------------------------------------------------------------------
      implicit none
      integer n
      integer*8 key(n)
      integer idx(n)
      integer i, ir, j, l, it
      integer*8 kt

      if (n .lt. 2) return
      l = n/2 + 1
      ir = n
 10   continue
      if (l .gt. 1) then
         l = l - 1
         kt = key(l)
         it = idx(l)
      else
         kt = key(ir)
         it = idx(ir)
         key(ir) = key(1)
         idx(ir) = idx(1)
         ir = ir - 1
         if (ir .eq. 1) then
            key(1) = kt
            idx(1) = it
            return
         endif
      endif
      i = l
      j = l + l
 20   if (j .le. ir) then
         if (j .lt. ir) then
            if (key(j) .lt. key(j+1)) j = j + 1
         endif
         if (kt .lt. key(j)) then
            key(i) = key(j)
            idx(i) = idx(j)
            i = j
            j = j + j
         else
            j = ir + 1
         endif
         goto 20
      endif
      key(i) = kt
      idx(i) = it
      goto 10
      end
