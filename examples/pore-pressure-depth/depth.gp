# Pore pressure versus depth: the largest |p_f| over the passage under the
# centre line, three hydraulic cases, on a linear and a logarithmic depth
# axis. Called by the Makefile with out, dir, train and title set; reads
# dir/depth.txt (pvstat measure=depth: z [m], a column per case [Pa]; the row
# above z = 0, the embankment top, is skipped).
set terminal pngcairo size 1100,560 font ",10"
set output out
set multiplot layout 1,2 title sprintf("Largest excess pore pressure over the passage versus depth under the centre line, train %s, 70 km/h, constant axle loads\nsoil=paper (b = 10^6 N s/m^4), embankment=paper-stiff, sleeper=mortar; %s", train, title)
set grid
set key bottom right opaque box
set xlabel "max_t |p_f| [kPa]"
set ylabel "z [m] (below the ground surface)"
set xrange [0:*]
f = dir."/depth.txt"
stats f using 1 nooutput
zmax = STATS_max
# zmin: the shallowest depth below the surface, for the logarithmic axis
stats f using ($1 > 0 ? $1 : NaN) nooutput
zmin = STATS_min
do for [k = 1:2] {
    if (k == 1) {
        set title "(a) linear depth"
        set yrange [zmax:0]
    } else {
        set title "(b) logarithmic depth (the surface itself is not shown)"
        set yrange [zmax * 1.2:zmin / 1.5]   # before the log scale: the linear range holds 0
        set logscale y
    }
    # z < 0 is the embankment top (p_f = 0); the logarithmic axis skips z = 0 too
    zcut = (k == 1) ? 0 : 1e-9
    plot f using ($1 < zcut ? NaN : $2/1000):($1 < zcut ? NaN : $1) with linespoints lw 1.5 pt 7 ps 0.5 title "permeable", \
         f using ($1 < zcut ? NaN : $3/1000):($1 < zcut ? NaN : $1) with linespoints lw 1.5 dt 2 pt 5 ps 0.5 title "impermeable (w_z = 0)", \
         f using ($1 < zcut ? NaN : $4/1000):($1 < zcut ? NaN : $1) with linespoints lw 1.2 dt 3 pt 4 ps 0.5 title "impermeable-dpdz (paper)"
}
unset multiplot
