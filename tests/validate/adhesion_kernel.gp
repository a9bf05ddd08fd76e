# adhesion_kernel.gp -- make validate's plot of the adhesion kernels at
# H = 1 (spec microsph.md 3): the C solver's values, the closed forms and
# the spec's check values.  gnuplot -e "out='FILE.png'" adhesion_kernel.gp
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Adhesion kernels at H = 1 (solver: lines; closed form: dots; spec check values: circles)"
set xlabel "s = r/H"; set ylabel "A(s)"; set grid; set key bottom center
set title "Model 1 (thesis Eq. 21)"
plot "adhesion_kernel.dat" u 1:2 w l lw 2 t "solver", \
     "" u 1:4 w p pt 7 ps 0.4 t "closed form", \
     "adhesion_kernel_check.dat" u ($1 == 1 ? $2 : NaN):3 w p pt 6 ps 2 t "check values"
set title "Model 2 (thesis Eq. 23)"; set key bottom right
plot "adhesion_kernel.dat" u 1:3 w l lw 2 t "solver", \
     "" u 1:5 w p pt 7 ps 0.4 t "closed form", \
     "adhesion_kernel_check.dat" u ($1 == 2 ? $2 : NaN):3 w p pt 6 ps 2 t "check values"
unset multiplot
