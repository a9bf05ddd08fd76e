# drop_on_surface.gp -- make validate's plot of the thesis drop on a surface
# (thesis 3.3.3, Fig. 41; docs/validation.md): the final shapes of the four
# drops (sigma rising), their surface particles and fitted circular caps,
# the contact width against time, and the final contact width against sigma
# (the thesis' claim: spreading decreases as sigma rises).
# gnuplot -e "out='FILE.png'" drop_on_surface.gp
# (data of msph-validate drop_on_surface: drop_shapes.dat, drop_caps.dat,
# drop_width.dat, drop_summary.dat)
set terminal pngcairo size 1500,900
set output out
set multiplot layout 2,3 title "Drop on a surface (thesis 3.3.3, Fig. 41): final shapes, R0 = 0.5 m, g = 9.81, beta = 0; effective sigma about 0.2 sigma (spec microsph.md 2)"
set grid
set xlabel "x (m)"; set ylabel "z (m)"
set key top left font ",9"
set xrange [*:*]; set yrange [-0.05:1.0]
row(n) = system(sprintf("awk '!/^#/ && NF {k++; if (k == %d) print}' drop_summary.dat", n))
do for [r=0:3] {
  L = row(r + 1)
  set title sprintf("sigma = %s N/m: W = %s m, theta = %s (arc), %s (cap) deg\n(vertical scale exaggerated)", word(L,1), word(L,2), word(L,6), word(L,4)) font ",10"
  plot "drop_shapes.dat" index r u ($4 == 1 ? $1 : NaN):2 w p pt 7 ps 0.35 lc rgb "#4477aa" t "main drop", \
       "" index r u ($4 == 0 ? $1 : NaN):2 w p pt 7 ps 0.35 lc rgb "#aaaaaa" t "other fluid (fragments)", \
       "" index r u ($3 == 1 ? $1 : NaN):2 w p pt 6 ps 0.7 lc rgb "#cc3311" t "surface particles", \
       "drop_caps.dat" index r u 1:2 w l lw 2 lc rgb "black" t "circular-cap fit", \
       0 w l lc rgb "gray" lw 3 t "floor (inner layer)"
}
set key top right
set title "Contact width against time"
set xlabel "t (s)"; set ylabel "W (m)"; set xrange [*:*]; set yrange [0:*]
plot for [r=0:3] "drop_width.dat" index r u 1:2 w lp pt 7 ps 0.5 \
     title "sigma = ".word(row(r + 1), 1)
set title "Final contact width against sigma (reference: decreasing)"
set logscale x; set xlabel "sigma (N/m)"; set ylabel "W (m)"
set xrange [50:10000]
plot "drop_summary.dat" u 1:2 w lp pt 7 ps 1.2 lw 2 t "contact width W", \
     "" u 1:3 w lp pt 5 ps 1 t "largest width"
unset multiplot
