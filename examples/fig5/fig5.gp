# The Figure 5 case: vertical velocity at the ground surface under the centre
# line, (a) time history, (b) receiver spectrum, three hydraulic cases.
# Called by the Makefile with out, dir, train, fmax and title set; reads
# dir/vz-CASE.txt (t, v_z) and dir/spec-CASE.txt (f, re, im, |v_z|, phase).
set terminal pngcairo size 1200,460 font ",10"
set output out
set multiplot layout 1,2 title sprintf("Vertical velocity at the ground surface (y = 0, z = 0), 250 km/h, constant axle loads, train %s\nsoil=paper, embankment=paper-stiff, sleeper=mortar; %s", train, title)
set grid
set key top right horizontal maxcols 2 opaque box
set offsets 0, 0, graph 0.3, 0   # head room for the key
set xlabel "t [s] (first axle at x = 0 at t = 0)"
set ylabel "v_z [mm/s] (positive down)"
set title "(a) time history"
set xrange [-0.3:2.3]
plot dir."/vz-permeable.txt" using 1:($2*1000) with lines lw 1.5 title "permeable", \
     dir."/vz-impermeable.txt" using 1:($2*1000) with lines lw 1.5 dt 2 title "impermeable (w_z = 0)", \
     dir."/vz-impermeable-dpdz.txt" using 1:($2*1000) with lines lw 1.2 dt 3 title "impermeable-dpdz (paper)"
set xlabel "f [Hz]"
set ylabel "|v_z(f)| [mm/s/Hz]"
set title "(b) spectrum"
set offsets 0, 0, 0, 0
set key top right vertical opaque box
set xrange [0:fmax]
plot dir."/spec-permeable.txt" using 1:($4*1000) with lines lw 1.5 title "permeable", \
     dir."/spec-impermeable.txt" using 1:($4*1000) with lines lw 1.5 dt 2 title "impermeable (w_z = 0)", \
     dir."/spec-impermeable-dpdz.txt" using 1:($4*1000) with lines lw 1.2 dt 3 title "impermeable-dpdz (paper)"
unset multiplot
