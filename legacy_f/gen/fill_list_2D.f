      subroutine fill_list_2D
c     ------------------------------------------------------------------
c     Initial configuration 1: fluid particles typed one by one
c     (particle-generation.md 5.1): count, then for each particle a
c     line x, z and a line u, w.  Hydrostatic state with the particle's
c     own z as free surface, i.e. rho = rho0, p = 0.  The Micro-SPH
c     fluid_offset and cylinders apply (add_fluid).
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      character*64 it
      integer nlist, n
      double precision x, z
      logical kept

      it = 'number of listed particles'
      write(6,'(A)') ' Number of fluid particles ?'
      call deck_read('I', trim(it))
      nlist = dk_vi(1)
      write(6,*) nlist
      if (nlist .lt. 0) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(nlist))//' is negative')
      if (nlist .ge. npar_max) call gen_fail(dk_ln(1), trim(it),
     &     'answer '//trim(fmt_int(nlist))//' exceeds the solver '//
     &     'limit np < '//trim(fmt_int(npar_max)))
      do n = 1, nlist
         it = 'particle '//trim(fmt_int(n))//' position x, z'
         write(6,'(A)') ' Position x, z ?'
         call deck_read('DD', trim(it))
         x = dk_vd(1)
         z = dk_vd(2)
         write(6,*) x, z
         gen_item = it
         gen_line = dk_ln(1)
         call add_fluid(x, z, kept)
         it = 'particle '//trim(fmt_int(n))//' velocity u, w'
         write(6,'(A)') ' Velocity u, w ?'
         call deck_read('RR', trim(it))
         write(6,*) dk_vr(1), dk_vr(2)
         if (kept) then
            up(np) = dk_vr(1)
            wp(np) = dk_vr(2)
            call hydrostatic_2D(z, z, rhop(np), pp(np), pm(np))
         endif
      end do
      end
