# A soil of your own against the paper's: (a) the vertical velocity at the
# ground surface under the centre line, (b) the pore pressure 1 m under it.
# Called by the Makefile with out, dir, train and title set; reads
# dir/vz-SOIL.txt and dir/pf1-SOIL.txt (t, permeable, impermeable; SOIL is
# ref or custom) and dir/compare.txt (the wave speeds).
set terminal pngcairo size 1200,480 font ",10"
set output out
getc(s, n) = real(system("awk '$1 == \"".s."\" { print $".n." }' ".dir."/compare.txt"))
lab(s) = sprintf("%s (V_s = %.0f m/s, V/c_R = %.2f)", s eq "ref" ? "paper soil" : "custom soil", getc(s, 2), getc(s, 4))
set multiplot layout 1,2 title sprintf("The paper soil against soil.par, train %s, 250 km/h, constant axle loads\nembankment=paper-stiff, sleeper=mortar; %s", train, title)
set grid
set key top right opaque box font ",9"
set xlabel "t [s] (first axle at x = 0 at t = 0)"
set xrange [-0.3:2.3]
set offsets 0, 0, graph 0.3, 0
set title "(a) vertical velocity at the ground surface (y = 0, z = 0), permeable"
set ylabel "v_z [mm/s] (positive down)"
plot dir."/vz-ref.txt" using 1:($2*1000) with lines lw 1.5 title lab("ref"), \
     dir."/vz-custom.txt" using 1:($2*1000) with lines lw 1.5 lc rgb "dark-orange" title lab("custom")
set title "(b) excess pore pressure 1 m under the centre line"
set ylabel "p_f [kPa]"
plot dir."/pf1-ref.txt" using 1:($2/1000) with lines lw 1.5 title "paper soil, permeable", \
     dir."/pf1-ref.txt" using 1:($3/1000) with lines lw 1.2 dt 2 lc 1 title "paper soil, impermeable", \
     dir."/pf1-custom.txt" using 1:($2/1000) with lines lw 1.5 lc rgb "dark-orange" title "custom soil, permeable", \
     dir."/pf1-custom.txt" using 1:($3/1000) with lines lw 1.2 dt 2 lc rgb "dark-orange" title "custom soil, impermeable"
unset multiplot
