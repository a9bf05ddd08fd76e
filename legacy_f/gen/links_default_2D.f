      subroutine links_default_2D
c     ------------------------------------------------------------------
c     Monaghan BC: boundary particles whose links were never set
c     (interior walls and gates, marked iprev = 0) get the legacy
c     default links (spec particle-generation.md 3.2, moving-
c     boundaries.md 8.1): previous = i-1, next = i+1, except i = 1 and
c     i = nbf+1 (previous = itself), i = nbf and i = nb (next = itself).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer i

      do i = 1, nb
         if (iprev(i) .eq. 0) then
            iprev(i) = i - 1
            inext(i) = i + 1
            if (i .eq. 1 .or. i .eq. nbf+1) iprev(i) = i
            if (i .eq. nbf .or. i .eq. nb) inext(i) = i
         endif
      end do
      end
