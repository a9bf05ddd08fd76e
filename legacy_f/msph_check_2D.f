c     msph_check_2D -- after the read of one MICROSPH line: the read
c     must have worked and the line must start with the expected
c     keyword, else a message naming the line and item (error_2D).
      subroutine msph_check_2D(ios, key, item, nl, line)
      implicit none
      integer ios, nl
      character*(*) key, item, line

      if (ios .ne. 0 .or. key .ne. item) call error_2D('MICROSPH', nl,
     &     item, 'expected "'//item//' values...", found "'//
     &     trim(line)//'"')
      end
