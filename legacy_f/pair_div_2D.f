c     pair_div_2D -- curvature sums of one pair of interface particles
c     (thesis Eq. 19 with the renormalisation of spec microsph.md 2 item
c     3): with dn = n^_j - n^_i, num_i += V_j dn.grad_i W,
c     num_j += V_i dn.grad_i W, den_i += V_j W, den_j += V_i W.
      subroutine pair_div_2D(i, j, drx, drz, rr2)
      include 'common.2D'
      integer i, j
      real(kind_p) drx, drz
      real rr2
      real frx, frz, Wab, dnx, dnz, dot

      if (i_interface(i) .ne. 1 .or. i_interface(j) .ne. 1) return
      call kernel_2D(drx, drz, rr2, frx, frz, Wab)
      dnx = unx(j) - unx(i)
      dnz = unz(j) - unz(i)
      dot = dnx*frx + dnz*frz
      curv_num(i) = curv_num(i) + pVol(j)*dot
      curv_num(j) = curv_num(j) + pVol(i)*dot
      curv_den(i) = curv_den(i) + pVol(j)*Wab
      curv_den(j) = curv_den(j) + pVol(i)*Wab
      end
