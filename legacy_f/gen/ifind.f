      integer function ifind(n, key, k)
c     ------------------------------------------------------------------
c     First position of the value k in the ascending array key(1..n)
c     (n+1 if k is larger than every key; the caller checks equality).
c     ------------------------------------------------------------------
      implicit none
      integer n
      integer*8 key(n), k
      integer lo, hi, mid

      lo = 1
      hi = n + 1
 10   if (lo .lt. hi) then
         mid = (lo + hi)/2
         if (key(mid) .lt. k) then
            lo = mid + 1
         else
            hi = mid
         endif
         goto 10
      endif
      ifind = lo
      end
