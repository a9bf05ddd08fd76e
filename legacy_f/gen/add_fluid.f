      subroutine add_fluid(x, z, kept)
c     ------------------------------------------------------------------
c     Appends a fluid particle of the initial fill (list, rectangle or
c     drop; particle-generation.md 5, 5.1) at (x, z) with the geometry
c     of the Micro-SPH block (docs/microsph.md, "Deck extension"):
c       * with fluid_offset the particle goes to (x + SX, z + SZ) (the
c         caller gives it the hydrostatic state of the unshifted z);
c       * a particle whose (displaced) position lies closer than
c         R + dx/2 to the centre of a cylinder is not created
c         (kept = .false.; counted in ms_nexcl).
c     Without these keywords this is add_particle(x, z).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      double precision x, z
      logical kept
      double precision xs, zs
      integer k

      xs = x
      zs = z
      if (ms_ln(17) .gt. 0) then
         xs = x + ms_off(1)
         zs = z + ms_off(2)
      endif
      kept = .true.
      do k = 1, ms_ncyl
         if (sqrt((xs - ms_cyl(1, k))**2 + (zs - ms_cyl(2, k))**2)
     &        .lt. ms_cyl(3, k) + dx/2.) kept = .false.
      end do
      if (kept) then
         call add_particle(xs, zs)
      else
         ms_nexcl = ms_nexcl + 1
      endif
      end
