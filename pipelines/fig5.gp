# Figure 5: vertical velocity at the ground surface (y = 0, z = 0).
# Called with out, dir, speed and emb set (-e "out='...'; dir='...'; speed='...'; emb='...'").
set terminal pngcairo size 1100,420 font ",10"
set output out
set multiplot layout 1,2 title sprintf("Vertical ground velocity under the centre line, %s, constant axle loads, embankment=%s", speed, emb)
set grid
set key top right
set xlabel "t [s]"
set ylabel "v_z [mm/s]"
set title "(a) time history"
set xrange [-0.5:2.5]
plot dir."/vz-permeable.txt" using 1:($2*1000) with lines lw 1.5 title "permeable", \
     dir."/vz-impermeable.txt" using 1:($2*1000) with lines lw 1.5 dt 2 title "impermeable"
set xlabel "f [Hz]"
set ylabel "|v_z(f)| [mm/s/Hz]"
set title "(b) spectrum"
set xrange [0:40]
set autoscale y
plot dir."/spec-permeable.txt" using 1:($4*1000) with lines lw 1.5 title "permeable", \
     dir."/spec-impermeable.txt" using 1:($4*1000) with lines lw 1.5 dt 2 title "impermeable"
unset multiplot
