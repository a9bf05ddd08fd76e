c     common_layout.f -- Fortran side of tests/test_c_units.sh (COMMON
c     layout): stores distinct values into members of every COMMON block
c     of legacy_f/common.2D, then calls the C side (common_layout.c),
c     which must find them through compat/bind/common_2d.h and
c     msph_common_state().
      program common_layout
      include 'common.2D'
      integer nfail
      i_kernel = 5
      i_periodicOBs(3) = 7
      ndt_DBCPerform = 15
      h_SWL = 1.25
      beta_lim = 0.75
      nstart = 801
      grz = -9.81
      one_over_2h = 12.5
      nct_ini = 2704
      zmin_container = -0.015
      xmin_container_double = -0.5d0
      nlost = 3
      D_acc = 0.125
      xp(1) = 1.5
      zo(npar) = 2.5
      up(7) = 3.5
      TEm1(npar) = 4.5
      vort_b(9) = 5.5
      A_MLS(4, 10) = 6.5
      beta1z_MLS(11) = 7.5
      ar_dump(12) = 8.5
      deltap_fwd(nb_max) = 9.5
      iBP_next(13) = 14
      iflag(npar) = 1
      nc(9, 1) = 11
      nc(nct_max, 2) = 12
      nc_keep(5) = 13
      ibox(3, 5, 2) = 77
      ibox(nplink_max, nct_max, 1) = 78
      idump_steps(64) = 30
      i_adhesion_model = 2
      iregion_line(nregion_max) = 41
      adh_c2 = 0.375
      region_val(3, 2) = 0.625
      beta_phase(nphase_max) = 0.875
      iphase(npar) = 3
      i_interface(5) = 1
      anorm(6) = 10.5
      fst_z(npar) = 11.5
      iopt_gate = 1
      nprescr = 17
      VXgate = 0.05
      tw_wavem(nfreq_max) = 1.75
      u_prescr(nprescr_max) = 2.25
      x_ini(nb_max) = 3.25
      call check_layout(nfail)
      if (nfail .ne. 0) call exit(1)
      end
