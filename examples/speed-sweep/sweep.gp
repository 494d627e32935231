# The speed sweep: (a) the largest |u_z|, (b) the largest |v_z| at the ground
# surface under the centre line versus the train speed, with the ground's
# shear and Rayleigh speeds and the critical speed (the largest |u_z|).
# Called by the Makefile with out, dir, train and title set; reads
# dir/sweep-uz.txt, dir/sweep-vz.txt (speed [m/s], a column per case),
# dir/crit.txt and dir/waves.txt.
set terminal pngcairo size 1200,480 font ",10"
set output out
getw(name) = real(system("awk '$1 == \"".name."\" { print $3 }' ".dir."/waves.txt"))
vs = getw("Vs")
cr = getw("cR_undrained")
# the speed [km/h] of the largest |u_z| and of the first maximum of |v_z| (permeable)
getc(c, kind) = system("awk '$1 == \"".c."\" && $2 == \"permeable\" && $3 == \"".kind."\" { print $5 }' ".dir."/crit.txt")
set multiplot layout 1,2 title sprintf("Speed sweep, train %s, constant axle loads, ground surface under the centre line (y = 0, z = 0)\nsoil=paper (V_s = %.1f km/h, c_R = %.1f km/h undrained), embankment=paper-stiff; %s", train, vs, cr, title)
set grid
set key bottom right opaque box
set xlabel "V [km/h]"
set x2tics 0.1 format "%.1f"
set link x2 via x / vs inverse x * vs
set x2label "V / V_s"
set yrange [0:*]
set offsets 0, 0, graph 0.12, 0   # room for the label above the curves
do for [c in "uz vz"] {
    vcs = getc(c, c eq "uz" ? "largest" : "first-max")
    vc = (vcs eq "none" || vcs eq "") ? NaN : real(vcs)
    set arrow 1 from vs, graph 0 to vs, graph 1 nohead dt 4 lc rgb "gray40"
    set arrow 2 from cr, graph 0 to cr, graph 1 nohead dt 3 lc rgb "gray60"
    unset arrow 3
    unset label 3
    if (vc == vc) { set arrow 3 from vc, graph 0 to vc, graph 0.9 nohead lw 2 lc rgb "dark-green" }
    set label 1 "V_s" at vs, graph 0.04 left offset 0.3,0 font ",8"
    set label 2 "c_R" at cr, graph 0.04 right offset -0.3,0 font ",8"
    if (vc == vc) { set label 3 sprintf("%s: %.0f km/h", c eq "uz" ? "largest" : "first maximum", vc) at vc, graph 0.95 center font ",8" tc rgb "dark-green" }
    if (c eq "uz") {
        set title "(a) largest displacement: the critical speed"
        set ylabel "max_t |u_z| [mm]"
    } else {
        set title "(b) largest velocity (the paper's Figure 4), its first maximum"
        set ylabel "max_t |v_z| [mm/s]"
    }
    f = dir."/sweep-".c.".txt"
    plot f using ($1*3.6):($2*1000) with linespoints lw 1.5 pt 7 ps 0.6 title "permeable", \
         f using ($1*3.6):($3*1000) with linespoints lw 1.5 dt 2 pt 5 ps 0.6 title "impermeable (w_z = 0)"
}
unset multiplot
