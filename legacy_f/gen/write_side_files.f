      subroutine write_side_files
c     ------------------------------------------------------------------
c     The small files of the generator (file-formats.md 2.4 - 2.9):
c     matlabin, gate, obstacle, wavemaker, Floating_Bodies.txt,
c     Tsunami_Landslide.txt (list-directed), and RESTART for start
c     option 2, and fort.66 for the wavemakers after the first one.
c     The wedge positions file: write_wedge_positions_2D.
c     ------------------------------------------------------------------
      include 'common_gen.2D'
      integer iu, j, n

      iu = 24
      call open_out(iu, 'matlabin')
      write(iu,*) np
      write(iu,*) vlx
      write(iu,*) vly
      write(iu,*) vlz
      write(iu,*) out
      write(iu,*) nb
      write(iu,*) nbf
      close(iu)

      if (i_restartRun .eq. 2) then
         call open_out(iu, 'RESTART')
         write(iu,'(I8,E16.8,I8,E16.8)') 0, 0.0, 0, dt
         close(iu)
      endif

      call open_out(iu, 'gate')
      write(iu,*) iopt_gate1
      do j = 1, ngate
         write(iu,*) gt_i1(j)
         write(iu,*) gt_i2(j)
         write(iu,*) gt_vx(j), gt_vz(j)
         write(iu,*) gt_t(j)
      end do
      close(iu)

      call open_out(iu, 'obstacle')
      write(iu,*) iopt_obst1
      do j = 1, nrect
         write(iu,*) 1
         write(iu,*) ob_x1(j)
         write(iu,*) ob_x2(j)
         write(iu,*) 0.
         write(iu,*) 0.
         write(iu,*) ob_zinf(j)
         write(iu,*) ob_z2(j)
         write(iu,*) ob_s(j)
      end do
      close(iu)

c     the first wavemaker goes to wavemaker, the others to fort.66
c     (the legacy closes the file after the first one, 8.3)
      call open_out(iu, 'wavemaker')
      write(iu,*) iopt_wm1
      do j = 1, nwm
         if (j .eq. 2) then
            iu = 66
            call open_out(iu, 'fort.66')
         endif
         write(iu,*) wm_type(j)
         write(iu,*) wm_i1(j)
         write(iu,*) wm_i2(j)
         write(iu,*) wm_xc(j)
         write(iu,*) wm_xs(j)
         write(iu,*) wm_swl(j)
         write(iu,*) wm_flap(j)
         write(iu,*) wm_str(j)
         write(iu,*) wm_tw(j)
         write(iu,*) wm_name(j)
         write(iu,*) wm_nf(j)
         do n = 1, wm_nf(j)
            write(iu,*) wm_A(n, j)
            write(iu,*) wm_T(n, j)
            write(iu,*) wm_ph(n, j)
            write(iu,*) wm_t0(n, j)
         end do
         if (j .eq. 1) close(iu)
      end do
      if (nwm .ge. 2) close(iu)
      iu = 24

c     Floating_Bodies.txt: flag, nbfm, then one block per body (2.7)
      call open_out(iu, 'Floating_Bodies.txt')
      write(iu,*) iopt_FB
      write(iu,*) nbfm
      do j = 1, nfb
         write(iu,*) j
         write(iu,*) fb_M(j)
         write(iu,*) fb_I(j)
         write(iu,*) fb_X(j), fb_Z(j)
         write(iu,*) fb_rho(j)
         write(iu,*) fb_sw(j)
         write(iu,*) fb_mu(j)
         write(iu,*) fb_xc(j), fb_zc(j)
         write(iu,*) fb_U(j), fb_W(j), fb_Om(j)
         write(iu,*) fb_last(j)
      end do
      close(iu)

c     Tsunami_Landslide.txt: the wedge flag, and tan(beta) with a
c     wedge (2.6)
      call open_out(iu, 'Tsunami_Landslide.txt')
      write(iu,*) iopt_RaichlenWedge
      if (iopt_RaichlenWedge .eq. 1) write(iu,*) tan_wedge
      close(iu)
      end
