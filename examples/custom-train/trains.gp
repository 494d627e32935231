# A train of your own against the reference train: the vertical velocity at
# the ground surface (a) under the centre line, (b) 10 m beside it. Called by
# the Makefile with out, dir and title set; reads dir/vz-WHICH-y0.txt and
# dir/vz-WHICH-y10.txt (t, v_z; WHICH is train or ref) and dir/compare.txt
# (the names).
set terminal pngcairo size 1200,460 font ",10"
set output out
name(w) = system("awk '$1 == \"".w."\" { gsub(/_/, \" \", $2); print $2 }' ".dir."/compare.txt")
speed = "100 km/h"
set multiplot layout 1,2 title sprintf("Vertical velocity at the ground surface, %s, constant axle loads: %s against %s\nsoil=paper, embankment=paper-stiff, sleeper=mortar; %s", speed, name("train"), name("ref"), title)
set grid
set key top right opaque box
set xlabel "t [s] (first axle at x = 0 at t = 0)"
set ylabel "v_z [mm/s] (positive down)"
set xrange [-1:6]
set offsets 0, 0, graph 0.15, 0
do for [k = 1:2] {
    r = (k == 1) ? "y0" : "y10"
    set title (k == 1) ? "(a) under the centre line (y = 0)" : "(b) 10 m beside it (y = 10 m)"
    plot dir."/vz-train-".r.".txt" using 1:($2*1000) with lines lw 1.5 title name("train"), \
         dir."/vz-ref-".r.".txt" using 1:($2*1000) with lines lw 1.2 dt 2 title name("ref")
}
unset multiplot
