c     msph_line_2D -- the next line of MICROSPH (unit 17) for item;
c     a missing line stops with a message (error_2D).
      subroutine msph_line_2D(nl, line, item)
      implicit none
      integer nl
      character*(*) line, item
      integer ios

      read(17, '(a)', iostat = ios) line
      if (ios .ne. 0) call error_2D('MICROSPH', nl + 1, item,
     &     'missing (the file ends here)')
      nl = nl + 1
      end
