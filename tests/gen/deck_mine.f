      program deck_mine
c     Driver for test_deck_reader.sh: the same five reads as
c     deck_native.f90, done by the legacy_f deck reader (deck_read).
      include 'common_gen.2D'
      call gen_init
      call deck_read('I', 'q1')
      write(6,'(A,I0)') 'R1 ', dk_vi(1)
      call deck_read('RI', 'q2')
      write(6,'(A,Z8.8,1X,I0)') 'R2 ', dk_vr(1), dk_vi(2)
      call deck_read('DD', 'q3')
      write(6,'(A,Z16.16,1X,Z16.16)') 'R3 ', dk_vd(1), dk_vd(2)
      call deck_read('RRR', 'q4')
      write(6,'(A,3(Z8.8,1X))') 'R4 ', dk_vr(1), dk_vr(2), dk_vr(3)
      call deck_read('III', 'q5')
      write(6,'(A,3(I0,1X))') 'R5 ', dk_vi(1), dk_vi(2), dk_vi(3)
      end
