# A harmonic load and its Doppler band: (a) the vertical velocity at the
# ground surface under the centre line, (b) its receiver spectrum with the
# band f0 / (1 + V/c_R) .. f0 / (1 - V/c_R). Called by the Makefile with out,
# dir, train, x1, x2 (m), L (the train's length, m) and title set; reads dir/vz-CASE.txt, dir/spec-CASE.txt
# and dir/band.txt (f0, V, c_R, the limits, in the permeable row).
set terminal pngcairo size 1200,460 font ",10"
set output out
getb(n) = system("awk '$1 == \"permeable\" { print $".n." }' ".dir."/band.txt")
f0 = real(getb(2)); V = real(getb(3)); cr = real(getb(4)); flo = real(getb(5)); fhi_s = getb(6)
fin = (fhi_s ne "inf")
fhi = fin ? real(fhi_s) : 0
set multiplot layout 1,2 title sprintf("Harmonic load f_0 = %g Hz at V = %.1f km/h (V/c_R = %.2f), train %s, ground surface (y = 0, z = 0)\nsoil=paper, embankment=paper-stiff, sleeper=mortar; %s", f0, V * 3.6, V / cr, train, title)
set grid
set title "(a) time history"
set xlabel "t [s] (first axle at x = 0 at t = 0)"
set ylabel "v_z [mm/s] (positive down)"
set xrange [-1.5:L / V + 1.5]
set key top right opaque box
# the windows of the time-domain estimate: the first axle x2..x1 m ahead of
# the receiver, the last x1..x2 m behind it
set object 1 rect from -x2 / V, graph 0 to -x1 / V, graph 1 fc rgb "#eeeeff" fs solid noborder behind
set label 11 "ahead" at -(x1 + x2) / (2 * V), graph 0.05 center font ",8"
set object 2 rect from (L + x1) / V, graph 0 to (L + x2) / V, graph 1 fc rgb "#ffeeee" fs solid noborder behind
set label 12 "behind" at L / V + (x1 + x2) / (2 * V), graph 0.05 center font ",8"
plot dir."/vz-permeable.txt" using 1:($2*1000) with lines lw 1.2 title "permeable", \
     dir."/vz-impermeable.txt" using 1:($2*1000) with lines lw 1.2 dt 2 title "impermeable (w_z = 0)"
unset object 1
unset object 2
unset label 11
unset label 12
set title "(b) receiver spectrum and the Rayleigh wave's Doppler band"
set xlabel "f [Hz]"
set ylabel "|v_z(f)| [mm/s/Hz]"
set xrange [0:2.5 * f0]
set arrow 1 from flo, graph 0 to flo, graph 1 nohead dt 4 lc rgb "gray30"
set label 1 sprintf("f_0/(1+V/c_R) = %.2f Hz", flo) at flo, graph 0.03 left rotate by 90 offset -0.6,0 font ",8"
if (fin) {
    set arrow 2 from fhi, graph 0 to fhi, graph 1 nohead dt 4 lc rgb "gray30"
    set label 2 sprintf("f_0/(1-V/c_R) = %.2f Hz", fhi) at fhi, graph 0.03 left rotate by 90 offset -0.6,0 font ",8"
}
set arrow 3 from f0, graph 0 to f0, graph 1 nohead dt 3 lc rgb "gray60"
set label 3 "f_0" at f0, graph 0.97 left offset 0.3,0 font ",8"
plot dir."/spec-permeable.txt" using 1:($4*1000) with lines lw 1.5 title "permeable", \
     dir."/spec-impermeable.txt" using 1:($4*1000) with lines lw 1.5 dt 2 title "impermeable (w_z = 0)"
unset multiplot
