# The leaky surface: peaks against chi, the paper's limits as lines.
# Called with out, dir and speeds set (-e "out='...'; dir='...'; speeds='70 250'").
set terminal pngcairo size 1100,420 font ",10"
set output out
set multiplot layout 1,2 title "Leaky ground surface (i w w_z = chi p_f) between the permeable and the impermeable limits: Figure 5 case, paper5, embankment paper-stiff"
set grid
set logscale x
set format x "10^{%T}"
set xlabel "surface conductance chi [m/(Pa s)]"
set key bottom left
set xrange [5e-11:2e-4]
set ylabel "peak v_z at y = 0, z = 0 / its permeable value"
set title "(a) ground surface velocity (1: permeable; symbols at the right: impermeable)"
lim(f, col, row) = real(system(sprintf("awk '$1 == \"%s\" { print $%d }' %s", row, col, f)))
f(i) = dir."/leaky-".word(speeds, i).".txt"
n = words(speeds)
plot for [i=1:n] f(i) using ($1 > 0 ? $1 : 1/0):($2/lim(f(i), 2, "inf")) with linespoints lw 1.5 lc i \
         title word(speeds, i)." km/h", \
     for [i=1:n] "+" using (1.5e-4):(lim(f(i), 2, "0")/lim(f(i), 2, "inf")) every ::0::0 with points pt 7 ps 1.2 lc i \
         notitle, \
     1 with lines dt 2 lc rgb "gray" notitle
set ylabel "peak p_f at z = 1 m [kPa]"
set title "(b) pore pressure 1 m deep (dashed: permeable, dotted: impermeable)"
plot for [i=1:n] f(i) using ($1 > 0 ? $1 : 1/0):($3/1000) with linespoints lw 1.5 lc i title word(speeds, i)." km/h", \
     for [i=1:n] lim(f(i), 3, "inf")/1000 with lines dt 2 lc i notitle, \
     for [i=1:n] lim(f(i), 3, "0")/1000 with lines dt 3 lc i notitle
unset multiplot
