#!/usr/bin/env bash
# A/B figures for `make bench`: issue 24's table rows that one sitting can
# measure, this build against a base build made here and now, so that both
# see the same machine. The base is BASE (a git revision; default HEAD~1, the
# commit before this one), exported with git archive into a scratch folder and
# built there (nothing of this worktree is touched). Runs alternate, base
# first in odd pairs and this build first in even ones; each row prints both
# medians and the median of the pairs' ratios this/base (< 1: faster here).
# PAIRS (default 3) sets the pairs. BASE=none skips the A/B block. AB_ROWS=all
# adds the roughness spectrum of pipeline.sh (a few minutes per pair).
. "$(dirname "$0")/lib.sh"
pairs=${PAIRS:-3}
base_rev=${BASE:-HEAD~1}
[ "$base_rev" = none ] && { echo "  (BASE=none: no A/B)"; exit 0; }
rev=$(git -C "$top" rev-parse --short "$base_rev" 2>/dev/null) ||
    { echo "  A/B: BASE=$base_rev is not a revision of $top (set BASE=rev or BASE=none)"; exit 1; }
mkdir base
git -C "$top" archive "$rev" | tar -x -C base
echo "  base $rev ($(git -C "$top" log -1 --format=%s "$rev" | cut -c1-60)...), built here:"
if ! make -C base -s -j2 all build/rel/bench/bench_kernel > base.log 2>&1; then
    echo "  A/B: the base $rev does not build (tail of its log:)"; tail -5 base.log | sed 's/^/    /'; exit 1
fi
A=$T/base/build/rel B=$(cd "$top/${BUILD:-build/rel}" && pwd)

# calc EXPR: awk's value of EXPR (numbers in e-notation welcome, unlike bc)
calc() { awk "BEGIN { printf \"%.10g\\n\", $1 }"; }
# median of stdin's numbers
median() { sort -g | awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# wall DIR CMD: seconds of CMD with DIR/bin first on PATH
wall() {
    local d=$1 s e
    shift
    s=$(date +%s.%N)
    PATH="$d/bin:$PATH" "$@" > /dev/null
    e=$(date +%s.%N)
    calc "$e - $s"
}
# pair NAME UNIT SCALE CMD...: PAIRS alternating runs of CMD (a function of
# the build directory printing one number), medians and the ratio's median
pair() {
    local name=$1 unit=$2 scale=$3 i a b
    shift 3
    : > a.txt; : > b.txt; : > r.txt
    for i in $(seq "$pairs"); do
        if [ $((i % 2)) = 1 ]; then a=$("$@" "$A"); b=$("$@" "$B"); else b=$("$@" "$B"); a=$("$@" "$A"); fi
        echo "$a" >> a.txt; echo "$b" >> b.txt
        calc "$b / $a" >> r.txt
    done
    printf '  %-40s base %9.3g %s, this %9.3g %s: this/base %.2f (median of %d pairs)\n' "$name" \
        "$(calc "$(median < a.txt) * $scale")" "$unit" "$(calc "$(median < b.txt) * $scale")" "$unit" \
        "$(median < r.txt)" "$pairs"
}

# Figure 5 at tol=1e-3: the whole chain, wall seconds (goal <= 2 s)
fig5() {
    wall "$1" sh -c 'pvkernel speed=250km/h y=0 hydraulic=permeable,impermeable tol=1e-3 |
        pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vz warn=n | pvstat'
}
# kernel evaluations per second on one core (goal >= 5e6)
evals() { BENCH_ONLY=evals "$1/bench/bench_kernel" | awk '/^kernel:/ { print $2; exit }'; }
# pvcouple per q and hydraulic case (one thread, no check: one solve each) on
# this build's kernel stream, milliseconds
"$B/bin/pvkernel" speed=250km/h y=0 hydraulic=permeable,impermeable > g16.pv
"$B/bin/pvkernel" speed=250km/h y=0 hydraulic=permeable,impermeable modes=64 nq=128 > g64.pv
# per_solve FILE DIR: seconds per q and hydraulic case (FILE's compliance
# frames hold both cases)
per_solve() {
    local n
    n=$("$B/bin/pvinfo" brief=y meta=n stats=n "$1" | grep -c ' output\[')
    calc "$(wall "$2" pvcouple threads=1 check=n embankment=paper-stiff "$1") / (2 * $n)"
}
couple16() { per_solve g16.pv "$1"; }
couple64() { per_solve g64.pv "$1"; }

# the roughness spectrum of pipeline.sh: ICE 3 on mezher2016 at 200 km/h, 13 load frequencies
spectrum() {
    wall "$1" sh -c 'for f in 4 5 6.3 8 10 12.5 16 20 25 31.5 40 50 63; do
        fmax=$(awk -v f=$f "BEGIN { g = f < 10 ? 10 : f; printf \"%.6g\", 1.2 * g * (200 / 3.6) / 50 }")
        pvkernel soil=mezher2016 speed=200km/h f0=$f window=7.2 fmax=$fmax modes=8 accuracy=1 y=8,16,32,64 \
            hydraulic=permeable threads=2 | pvcouple embankment=paper-stiff > rc$f.pv
        pvrough train=ice3 rc$f.pv > rf$f.pv && pvload train=ice3 forces=rf$f.pv rc$f.pv > rl$f.pv || exit 1
    done; pvrlevels roughness=fra6+cnossos-m rl*.pv'
}

pair "Figure 5 at tol=1e-3 (goal <= 2 s)" s 1 fig5
pair "kernel evaluations per core (a rate: > 1 faster; goal 5e6/s)" /s 1 evals
pair "pvcouple per q and case, 16 modes" ms 1000 couple16
pair "pvcouple per q and case, 64 modes" ms 1000 couple64
[ "${AB_ROWS:-}" = all ] && pair "roughness spectrum, 13 load frequencies" s 1 spectrum
exit 0
