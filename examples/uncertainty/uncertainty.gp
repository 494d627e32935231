# The Monte Carlo's distributions and their convergence: (a, b) histograms of
# KB_Fmax and VdB at 16 m with the mean, the 95th percentile and mean +
# 1.645 sigma; (c, d) the 95th percentile and its 95 % confidence interval
# against the number of samples. Called by the Makefile with out, dir (the
# study's folder: table.csv, stats.csv, convergence.csv) and title set.
set terminal pngcairo noenhanced size 1200,900 font ",10"
set output out
set datafile separator ","
stat(m, col) = real(system("awk -F, -v m=".m." -v col=".col." 'NR == 1 { for (j = 1; j <= NF; j++) c[$j] = j; next } $1 == m { print $c[col] }' ".dir."/stats.csv"))
colof(name) = int(system("awk -F, -v n=".name." 'NR == 1 { for (j = 1; j <= NF; j++) if ($j == n) print j }' ".dir."/table.csv"))
set multiplot layout 2,2 title "Uncertain site: V_s of two layers and the half-space lognormal, cov 20 %, correlated 0.7; damping cov 30 %\nICE 3 at 160 km/h, v_z at 16 m; ".title
set grid
set key top right opaque box
do for [m in "KB_Fmax VdB"] {
    c = colof(m)
    n = stat(m, "n")
    # the range: 0 (KB) or p5 - 6 dB (VdB) to twice the p95 (KB) or p95 + 12 dB; the tail beyond is counted
    xmin = m eq "KB_Fmax" ? 0 : stat(m, "p5") - 6
    xmax = m eq "KB_Fmax" ? 2 * stat(m, "p95") : stat(m, "p95") + 12
    w = (xmax - xmin) / 30.0
    beyond = int(system("awk -F, -v c=".c." -v x=".sprintf("%.10g", xmax)." 'NR > 1 && $c > x { n++ } END { print n + 0 }' ".dir."/table.csv"))
    set xrange [xmin:xmax]
    set boxwidth w absolute
    unset key
    set title sprintf("(%s) %s: %d samples (%d beyond the right edge)", m eq "KB_Fmax" ? "a" : "b", m, n, beyond)
    set xlabel m eq "KB_Fmax" ? "KB_Fmax [1]" : "VdB [dB re 2.54e-8 m/s]"
    set ylabel "samples"
    set yrange [0:*]
    set arrow 1 from stat(m, "mean"), graph 0 to stat(m, "mean"), graph 1 nohead lc rgb "#1f4e9a" lw 2
    set arrow 2 from stat(m, "p95"), graph 0 to stat(m, "p95"), graph 1 nohead lc rgb "#b35806" lw 2
    set arrow 3 from stat(m, "mean+1.645sd"), graph 0 to stat(m, "mean+1.645sd"), graph 1 nohead lc rgb "dark-green" lw 2 dt 2
    set label 1 "mean" at stat(m, "mean"), graph 0.95 left offset 0.3,0 tc rgb "#1f4e9a"
    set label 2 "p95" at stat(m, "p95"), graph 0.9 left offset 0.3,0 tc rgb "#b35806"
    set label 3 "mean+1.645 sigma" at stat(m, "mean+1.645sd"), graph 0.85 left offset 0.3,0 tc rgb "dark-green"
    plot dir."/table.csv" every ::1 using (w * floor(column(c) / w) + w / 2):(1.0) smooth frequency with boxes fs solid 0.4 lc rgb "gray50" notitle
    unset arrow
    unset label
}
set yrange [*:*]
set xrange [*:*]
set key top right opaque box
set logscale x
do for [m in "KB_Fmax VdB"] {
    set title sprintf("(%s) %s: the 95th percentile against the sample count", m eq "KB_Fmax" ? "c" : "d", m)
    set xlabel "samples"
    set ylabel m
    f = dir."/convergence.csv"
    plot f every ::1 using (strcol(1) eq m ? $2 : NaN):7:8 with filledcurves fc rgb "#f4c7a0" title "p95, 95 % interval", \
         f every ::1 using (strcol(1) eq m ? $2 : NaN):6 with linespoints pt 7 lc rgb "#b35806" title "p95", \
         f every ::1 using (strcol(1) eq m ? $2 : NaN):3 with linespoints pt 6 lc rgb "#1f4e9a" title "mean"
}
unset multiplot
