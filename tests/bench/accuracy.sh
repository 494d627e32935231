#!/usr/bin/env bash
# Accuracy against time for `make bench` (docs/ACCURACY.md): the Figure 5
# case (250 km/h, paper soil, paper5 train, embankment paper-stiff, both
# hydraulic cases) from the tools' defaults at several tol, its permeable
# centre-line peak v_z against a converged reference, with the chain's own
# estimate; then the same default against tol = 1e-3 for other speeds of the
# Figure 4 sweep and the 30 Hz loads of Figures 12-13. Times are medians of
# three runs of the whole pipeline, wall clock, on this machine.
. "$(dirname "$0")/lib.sh"

# run KERNEL-ARGS: the permeable peak (mm/s) and the err column, into peak.txt
# (pvcouple's own arguments in CPL, e.g. CPL=extrapolate=y)
run() {
    "$bin/pvkernel" y=0 hydraulic=permeable,impermeable "$@" | "$bin/pvcouple" embankment=paper-stiff ${CPL:-} |
        "$bin/pvload" train=paper5 | "$bin/pvifft" components=vz warn=n > hist.pv
    "$bin/pvstat" measure=summary format=text hist.pv |
        awk '$1 == "vz" && $2 == "y0:z0" && $5 == "permeable" { printf "%.4f %.3g\n", 1000 * $7, $12 }' > peak.txt
}
# timed KERNEL-ARGS: median wall seconds of three runs into sec
timed() {
    local t=()
    for i in 1 2 3; do
        local s e
        s=$(date +%s.%N)
        run "$@"
        e=$(date +%s.%N)
        t+=("$(echo "$e - $s" | bc -l)")
    done
    sec=$(printf '%s\n' "${t[@]}" | sort -g | sed -n 2p)
}

echo "Figure 5 case, 250 km/h: converged reference (|q| < 10 1/m, 960 m window, level 2, pad 16):"
for m in ${REF_MODES:-32 64}; do
    run speed=250km/h modes=$m accuracy=2 window=13.824 nq=3072
    read -r v _ < peak.txt
    eval "ref$m=$v"
    printf '  %3d modes: %.4f mm/s\n' "$m" "$v"
done
ref=$(echo "2 * $ref64 - $ref32" | bc -l) # the mortar form converges like 1/M
printf '  extrapolated in 1/M: %.4f mm/s (the reference below)\n' "$ref"

echo "accuracy against time from the defaults (speed=250km/h tol=...; +R: pvcouple extrapolate=y):"
printf '  %-20s %5s %5s %9s %10s %10s %10s\n' tol modes nq "time [s]" "peak" "error" "estimate"
for c in "1e-2" "5e-3" "3e-3" "1e-3" "5e-3 +R" "3e-3 +R" "1e-3 modes=32 +R"; do
    tol=${c%% *} more=${c#"$tol"} CPL=
    case $more in *+R) CPL=extrapolate=y more=${more%+R} ;; esac
    CPL=$CPL timed speed=250km/h tol=$tol $more
    read -r v est < peak.txt
    info=$("$bin/pvinfo" hist.pv | awk '/meta: footprint.modes=/ && !n++ { sub(/.*=/, ""); print }')
    nq=$("$bin/pvinfo" hist.pv | awk '/meta: q.count=/ && !n++ { sub(/.*=/, ""); print }')
    printf '  %-20s %5s %5s %9.2f %10.3f %+9.3f%% %9.2f%%\n' "$c" "$info" "$nq" "$sec" "$v" \
        "$(echo "100 * ($v - $ref) / $ref" | bc -l)" "$(echo "100 * $est" | bc -l)"
done

echo "other cases: the default (tol = 5e-3) against tol = 1e-3 (permeable peak v_z, mm/s):"
printf '  %-22s %10s %10s %10s %10s\n' case default "tol=1e-3" difference estimate
for c in "speed=70km/h" "speed=150km/h" "speed=200km/h" "speed=300km/h" "speed=70km/h f0=30" "speed=250km/h f0=30"; do
    run $c
    read -r v est < peak.txt
    run $c tol=1e-3
    read -r r _ < peak.txt
    printf '  %-22s %10.3f %10.3f %+9.2f%% %9.2f%%\n' "$c" "$v" "$r" "$(echo "100 * ($v - $r) / $r" | bc -l)" \
        "$(echo "100 * $est" | bc -l)"
done
