# The transfer from the free field into the two buildings per one-third-octave
# band: the physical model (pvbuild) beside the manuals' factors, per site.
# gnuplot -e "out='building.png'; dir='out'; sites='paper mezher2016'; title='...'" building.gp
set terminal pngcairo size 1200,800 font ",10"
set output out
ns = words(sites)
set multiplot layout ns, 2 title sprintf("ICE 3 at 160 km/h, 16 m: free field -> foundation -> floor, v_z (%s)", title)
set logscale x
set xrange [3.5:330]
set yrange [-60:30]
set xtics ("4" 4, "8" 8, "16" 16, "31.5" 31.5, "63" 63, "125" 125, "250" 250)
set ytics 10
set grid
set xlabel "one-third-octave band centre (Hz)"
set ylabel "transfer (dB)"
set key bottom left font ",8" spacing 0.9
do for [s in sites] {
  do for [b in "house block"] {
    f = dir.'/bands-'.s.'-'.b.'.txt'
    set title sprintf("%s, %s", b eq "house" ? "two-storey masonry house, floor 1" : "five-storey building, floor 2", s)
    plot f u 1:3 w lp lc rgb "#1f77b4" pt 7 ps 0.6 t "physical foundation (passage J0)", \
         f u 1:4 w lp lc rgb "#d62728" pt 7 ps 0.6 t "physical floor (passage J0)", \
         f u 1:5 w lp lc rgb "#1f77b4" dt 2 pt 6 ps 0.6 t "physical foundation (no passage)", \
         f u 1:6 w lp lc rgb "#d62728" dt 2 pt 6 ps 0.6 t "physical floor (no passage)", \
         f u 1:7 w l lc rgb "black" lw 2 t "FTA foundation", \
         f u 1:8 w l lc rgb "black" lw 2 dt 3 t "FTA floor", \
         f u 1:10 w l lc rgb "#2ca02c" lw 2 dt 4 t "German chain (shape, M) floor"
  }
}
unset multiplot
