# Measured beside predicted: one-third-octave L_v of both (top left), their
# difference per band (bottom left) and running KB_F of both (right).
# gnuplot -e "out='m.png'; dir='out'; title='...'; rec='existing.mseed'" measured.gp
set terminal pngcairo size 1200,700 font ",11"
set output out
set multiplot title sprintf("ICE 3 at 160 km/h, v_z at 16 m: measured (%s) beside predicted (%s)", rec, title)
set grid
set logscale x
set xrange [3.5:100]
set xtics ("4" 4, "8" 8, "16" 16, "31.5" 31.5, "63" 63)
set size 0.5, 0.62
set origin 0, 0.36
set ylabel "L_v (VdB, largest 1 s running rms)"
set key top right
set format x ""
plot dir.'/difference.txt' using 1:2 with linespoints pt 7 lc rgb "#c03020" title "measured", \
     '' using 1:3 with linespoints pt 6 lc rgb "#2050b0" title "predicted"
set size 0.5, 0.36
set origin 0, 0
set format x "%g"
set xlabel "one-third-octave band centre (Hz)"
set ylabel "measured - predicted (dB)"
set style fill solid 0.5
set boxwidth 0.18
set key off
set yrange [*:*]
plot dir.'/difference.txt' using 1:(0):($1 * 0.9):($1 * 1.11):($4 < 0 ? $4 : 0):($4 < 0 ? 0 : $4) \
        with boxxyerror lc rgb "#808080" notitle, \
     '' using 1:($4 - 0.4):(sprintf("%+.1f", $4)) with labels notitle, \
     0 with lines lc rgb "black" notitle
unset logscale x
set xtics auto
set xrange [*:*]
set size 0.5, 0.98
set origin 0.5, 0
set xlabel "time from the record's start (s)"
set ylabel "KB_F(t) (DIN 4150-2, per 1 mm/s)"
set key top right
set style fill empty
# each record against its own first sample
t0m = system("awk '!/^#/ && NF { print $1; exit }' ".dir."/kbf-measured.txt") + 0
t0p = system("awk '!/^#/ && NF { print $1; exit }' ".dir."/kbf-predicted.txt") + 0
plot dir.'/kbf-measured.txt' using ($1 - t0m):2 with lines lw 2 lc rgb "#c03020" title "measured", \
     dir.'/kbf-predicted.txt' using ($1 - t0p):2 with lines lw 2 lc rgb "#2050b0" title "predicted"
unset multiplot
