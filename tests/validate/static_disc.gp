# static_disc.gp -- make validate's plot of the static disc (spec
# microsph.md 2): colour against r/R for every fluid particle, and the
# curvature k R of the interface particles against their polar angle.
# gnuplot -e "out='FILE.png'" static_disc.gp (data: static_disc.dat)
set terminal pngcairo size 1100,450
set output out
set multiplot layout 1,2 title "Static disc: colour, normal and curvature of the first snapshot"
set grid
set title "Colour"; set xlabel "r/R"; set ylabel "c"; set xrange [0.5:1.5]
plot "static_disc.dat" u 1:2 w p pt 7 ps 0.4 t "fluid particles", \
     "" u ($3 == 1 ? $1 : NaN):2 w p pt 6 ps 0.8 t "interface particles"
set title "Curvature of the interface particles"; set xlabel "polar angle (degrees)"
set ylabel "k R (1 = exact)"; set xrange [-180:180]; set yrange [-2:3.5]
plot "static_disc.dat" u ($3 == 1 ? $4 : NaN):5 w p pt 7 ps 0.5 t "k R (sign: coloured disc)", \
     1 w l lw 2 t "1/R"
unset multiplot
