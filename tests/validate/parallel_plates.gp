# parallel_plates.gp -- make validate's plot of the thesis parallel plates
# (thesis 3.4.1, Fig. 42, Table 6; docs/validation.md): the final shapes
# for beta = 0, 2, 5, 10 with adhesion model 1 (top row) and model 2
# (middle row), the interface particles and the fitted circles of the
# menisci, and w/R (w the gap) against beta beside thesis Table 6.
# gnuplot -e "out='FILE.png'" parallel_plates.gp
# (data of msph-validate parallel_plates: pp_shapes.dat, pp_fits.dat,
# pp_summary.dat)
set terminal pngcairo size 1600,1100
set output out
set multiplot title "Fluid between parallel plates (thesis 3.4.1, Fig. 42, Table 6): sigma = 0, g = 0, final snapshot"
line(n) = system(sprintf("awk '!/^#/ && NF {k++; if (k == %d) print}' pp_summary.dat", n))
npanel = int(system("awk '!/^#/ && NF' pp_summary.dat | wc -l"))
set grid
set size ratio -1
set xrange [0.6:2.4]; set yrange [-0.05:0.95]
set xlabel "x (m)"; set ylabel "z (m)"
do for [p=1:npanel] {
  L = line(p)
  set size 0.25, 0.33
  set origin 0.25*((p-1)%4), 0.64 - 0.31*int((p-1)/4)
  set title sprintf("model %s, beta = %s: R = %s m, R/w = %s", word(L,1), word(L,2), word(L,5), word(L,6)) font ",10"
  plot "pp_shapes.dat" index (p-1) u 1:2 w p pt 7 ps 0.25 lc rgb "#4477aa" notitle, \
       "" index (p-1) u ($3 == 1 ? $1 : NaN):2 w p pt 6 ps 0.6 lc rgb "#cc3311" notitle, \
       "pp_fits.dat" index (p-1) u 1:2 w l lw 2 lc rgb "black" notitle, \
       0 w l lc rgb "gray" lw 2 notitle, 0.9 w l lc rgb "gray" lw 2 notitle
}
set size ratio 0
set size 0.9, 0.33; set origin 0.05, 0.0
set title "w/R of the receding interface against beta (w = gap; 0 = flat)" font ",11"
set xlabel "beta"; set ylabel "w/R"; set xrange [-0.5:10.5]; set yrange [*:*]
set key left top
plot "pp_summary.dat" index 0 u 2:10 w lp pt 7 ps 1.5 lw 2 t "model 1 (this code)", \
     "" index 1 u 2:10 w lp pt 5 ps 1.5 lw 2 t "model 2 (this code)", \
     "-" u 1:2 w lp pt 9 ps 2 lw 2 dt 2 lc rgb "black" t "thesis Table 6 (Model 1), w = 0.9 m"
0 0
2 0.648789
5 1.354
10 1.95525
e
unset multiplot
