      subroutine link_chain_2D(ia, ie, idir)
c     ------------------------------------------------------------------
c     Monaghan links of an open polyline ia..ie (spec particle-
c     generation.md 3.2, moving-boundaries.md 8.4): idir = 1 forward
c     (previous = i-1, next = i+1; first previous = itself, last next
c     = itself), idir = -1 backward (previous = i+1, next = i-1; first
c     next = itself, last previous = itself).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer ia, ie, idir, j

      do j = ia, ie
         if (idir .eq. 1) then
            iprev(j) = max(j-1, ia)
            inext(j) = min(j+1, ie)
         else
            iprev(j) = min(j+1, ie)
            inext(j) = max(j-1, ia)
         endif
      end do
      end
