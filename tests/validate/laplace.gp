# laplace.gp -- make validate's plot of the Laplace case: the pressure
# profile of the last snapshot and the history of the pressure jump, both
# in units of sigma/R_eff (1 = Laplace's law).
# gnuplot -e "out='FILE.png'" laplace.gp (data: laplace_profile.dat, laplace_history.dat)
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Laplace pressure jump of a disc at rest"
set grid
set title "Pressure, last snapshot"; set xlabel "r/R_{eff}"; set ylabel "p / (sigma/R_{eff})"
plot "laplace_profile.dat" u 1:2 w p pt 7 ps 0.4 t "fluid particles"
set title "Jump (inside - outside)"; set xlabel "t (s)"; set ylabel "dp / (sigma/R_{eff})"
plot "laplace_history.dat" u 1:2 w lp pt 7 ps 0.6 t "snapshots", \
     "" u ($4 == 1 ? $1 : NaN):2 w p pt 6 ps 1.5 t "averaged", 1 w l lw 2 t "Laplace"
unset multiplot
