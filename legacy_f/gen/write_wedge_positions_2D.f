      subroutine write_wedge_positions_2D
c     ------------------------------------------------------------------
c     Benchmark_4_initialPositions.dat (spec file-formats.md 2.9): x, z
c     of the sliding-wedge particles wd_i1..wd_i2, one line each,
c     format 2E18.10 of the double positions.  Only with a wedge.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, i

      iu = 25
      call open_out(iu, 'Benchmark_4_initialPositions.dat')
      do i = wd_i1, wd_i2
         write(iu,'(2E18.10)') xp(i), zp(i)
      end do
      close(iu)
      end
