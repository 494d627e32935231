# Helpers for the command-line tests, sourced by tests/cli/*.sh. Each check
# prints one "PASS suite/name" or "FAIL suite/name: why" line (tests/check.sh
# counts them). The tools come from PATH (tests/check.sh puts build/<v>/bin first).
set -u
export LC_ALL=C
suite=${suite:-$(basename "$0" .sh)}
top=$(cd "$(dirname "$0")/../.." && pwd) # the repository, before we move to $T
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"

pass() { echo "PASS $suite/$1"; }
fail() { echo "FAIL $suite/$1: $2"; }

# run CMD...: runs with stdout in $T/out, stderr in $T/err, status in $rc.
run() {
    "$@" >"$T/out" 2>"$T/err"
    rc=$?
}

# expect NAME STATUS [TEXT_IN_STDERR]: checks the last run.
expect() {
    local name=$1 want=$2 text=${3:-}
    if [ "$rc" -ne "$want" ]; then
        fail "$name" "exit status $rc, want $want; stderr: $(head -c 300 "$T/err")"
    elif [ -n "$text" ] && ! grep -qF -- "$text" "$T/err"; then
        fail "$name" "stderr lacks '$text': $(head -c 300 "$T/err")"
    else
        pass "$name"
    fi
}

# ---- Time limits. A command that hangs is killed after a limit, but a shared
# or slow machine (or a sanitizer build) must not look like a hang. Every
# limit is its seconds on a quiet machine times PV_TIME_SCALE; unset, the
# scale is measured once (tests/check.sh once per build, else here): the
# reference run below, best of three, against the PV_TIME_REF_MS it takes on a
# quiet two-core machine with the release build, never below 1. A machine four
# times slower measures about 4 and gets limits four times longer.
PV_TIME_REF_MS=${PV_TIME_REF_MS:-140}
PV_TIME_REFERENCE=${PV_TIME_REFERENCE:-pvkernel speed=70km/h modes=2 nq=512 threads=1}
# time_scale: prints the measured scale (an integer >= 1, rounded up).
time_scale() {
    local best="" t0 t1 ms i
    for i in 1 2 3; do
        t0=$(date +%s%N)
        $PV_TIME_REFERENCE > /dev/null 2>&1 || { echo "time_scale: '$PV_TIME_REFERENCE' failed" >&2; return 1; }
        t1=$(date +%s%N)
        ms=$(((t1 - t0) / 1000000))
        if [ -z "$best" ] || [ "$ms" -lt "$best" ]; then best=$ms; fi
    done
    echo $(((best + PV_TIME_REF_MS - 1) / PV_TIME_REF_MS > 1 ? (best + PV_TIME_REF_MS - 1) / PV_TIME_REF_MS : 1))
}
if [ -z "${PV_TIME_SCALE:-}" ]; then
    PV_TIME_SCALE=$(time_scale) || PV_TIME_SCALE=""
fi
if ! [[ ${PV_TIME_SCALE:-} =~ ^[1-9][0-9]*$ ]]; then
    echo "FAIL $suite/time-scale: PV_TIME_SCALE='${PV_TIME_SCALE:-}' is not a whole number >= 1 (measured or given)"
    PV_TIME_SCALE=4 # the suite still runs, with the limits of a slow machine
fi
export PV_TIME_SCALE
# limit SECS: prints SECS scaled to this machine.
limit() { echo $(($1 * PV_TIME_SCALE)); }
# within SECS CMD...: runs CMD under timeout(1) with the scaled limit; status
# 124 when it was killed.
within() {
    local s
    s=$(limit "$1")
    shift
    timeout "$s" "$@"
}

# refuse NAME STATUS TEXT CMD...: CMD fails with STATUS, one stderr line that
# starts with the tool's name and holds TEXT, nothing on stdout, within 60 s
# (scaled: limit).
# A streaming tool (STREAMING=1) may have passed on the frames before the
# fault; they must then read as an incomplete stream or as one shard of a
# grid (which pvifft refuses alone), never as a whole grid.
refuse() {
    local name=$1 want=$2 text=$3
    shift 3
    local streaming=${STREAMING:-0}
    within 60 "$@" >"$T/out" 2>"$T/err"
    rc=$?
    if [ "$rc" -eq 124 ]; then
        fail "$name" "hung (killed after $(limit 60) s)"
    elif [ "$rc" -ne "$want" ]; then
        fail "$name" "status $rc, want $want; stderr: $(head -c 300 "$T/err")"
    elif ! grep -qF -- "$text" "$T/err"; then
        fail "$name" "stderr lacks '$text': $(head -c 300 "$T/err")"
    elif [ "$(wc -l < "$T/err")" -ne 1 ] || ! grep -q '^pv[a-z]*: ' "$T/err"; then
        fail "$name" "not one line naming the tool: $(head -c 300 "$T/err")"
    elif [ -s "$T/out" ] && [ "$streaming" = 0 ]; then
        fail "$name" "wrote $(wc -c < "$T/out") bytes to stdout"
    elif [ -s "$T/out" ] && pvinfo "$T/out" > "$T/partial" 2>&1 && ! grep -q "(sharded), complete" "$T/partial"; then
        fail "$name" "what it wrote before failing reads as a whole stream"
    else
        pass "$name"
    fi
}

# check NAME CMD...: passes when the command succeeds.
check() {
    local name=$1
    shift
    if "$@"; then pass "$name"; else fail "$name" "failed: $*"; fi
}

# has FILE TEXT: the file contains the fixed string.
has() { grep -qF -- "$2" "$1"; }
# hasnot FILE TEXT: the file does not contain it.
hasnot() { ! grep -qF -- "$2" "$1"; }

# ---- Values. A value check must fail, not pass, when its row is missing or
# its value is empty, NaN or not a number: awk takes "" as 0, and "nan" as
# 0 (gawk) or as a NaN that every comparison is false for and every running
# maximum `if (e > m) m = e` drops (mawk). So values are checked as numbers
# before they are compared, and rows are looked up as exactly one row.

# A finite decimal number, as the tools print them (no nan, inf or hex).
NUM_RE='^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$'
# For awk programs that read values: isnum(x) is 1 for such a number; num(x)
# is x + 0, and counts in `nonnum` the values that are not numbers, which the
# END block must test (`exit !(nonnum == 0 && n == ... && m < ...)`).
AWK_NUM='function isnum(x) { return x ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/ }
function num(x) { if (!isnum(x)) nonnum++; return x + 0 }
'

# isnum X...: every X is a finite number.
isnum() {
    local x
    [ $# -gt 0 ] || return 1
    for x in "$@"; do [[ $x =~ $NUM_RE ]] || return 1; done
}

# lt X Y...: X < Y for every Y; false when any of them is not a number.
lt() {
    isnum "$@" && [ $# -ge 2 ] || return 1
    awk -v x="$1" 'BEGIN { for (i = 1; i < ARGC; i++) if (!(x + 0 < ARGV[i] + 0)) exit 1; exit 0 }' "${@:2}"
}
# gt X Y...: X > Y for every Y; false when any of them is not a number.
gt() {
    isnum "$@" && [ $# -ge 2 ] || return 1
    awk -v x="$1" 'BEGIN { for (i = 1; i < ARGC; i++) if (!(x + 0 > ARGV[i] + 0)) exit 1; exit 0 }' "${@:2}"
}
# between X LO HI: LO < X < HI, all numbers.
between() { [ $# -eq 3 ] && gt "$1" "$2" && lt "$1" "$3"; }
# near X WANT TOL: |X - WANT| <= TOL, all numbers.
near() {
    [ $# -eq 3 ] && isnum "$@" || return 1
    awk -v x="$1" -v w="$2" -v t="$3" 'BEGIN { d = x - w; if (d < 0) d = -d; exit !(d <= t + 0) }'
}

# calc EXPR NAME=VALUE...: prints the awk expression's value over the named
# numbers; prints nothing and fails when a value is not a number.
calc() {
    local expr=$1 a vars=()
    shift
    for a in "$@"; do
        isnum "${a#*=}" || return 1
        vars+=(-v "$a")
    done
    awk "${vars[@]}" "BEGIN { printf \"%.17g\\n\", $expr }"
}

# row FILE COND: prints the one line of FILE (comments aside) where the awk
# condition holds, e.g. row p.txt '$1 == "vz" && $2 == "y0:z0"'; none or
# several is a failure, said on stderr.
row() {
    local n
    n=$(awk "!/^#/ && ($2) { n++ } END { print n + 0 }" "$1") || return 1
    if [ "$n" -ne 1 ]; then
        echo "row: $n lines of $1 match $2, want 1" >&2
        return 1
    fi
    awk "!/^#/ && ($2)" "$1"
}
# field FILE COND N: field N of that one row, which must be a number.
field() {
    local line v
    line=$(row "$1" "$2") || return 1
    v=$(printf '%s\n' "$line" | awk -v n="$3" '{ print $n }')
    isnum "$v" || { echo "field: '$v' in '$line' is not a number" >&2; return 1; }
    printf '%s\n' "$v"
}
# meta INFO KEY: the value of the one line "meta: KEY=value" of pvinfo's
# output, which must be a number.
meta() {
    local v
    v=$(row "$1" "/^  meta: $2=/" | sed "s/^  meta: $2=//") || return 1
    isnum "$v" || { echo "meta: $2='$v' is not a number" >&2; return 1; }
    printf '%s\n' "$v"
}

# numeric FILE [N]: every line of FILE that is not empty or a comment holds
# numbers only, and there are N such lines (at least one without N).
numeric() {
    awk -v want="${2:-}" "$AWK_NUM"'!/^#/ && NF { n++; for (i = 1; i <= NF; i++) num($i) }
        END { exit !(nonnum == 0 && n > 0 && (want == "" || n == want + 0)) }' "$1"
}

# finite INFO: pvinfo's output (with stats) shows every frame of the stream
# with statistics and not one NaN or infinity in them.
finite() {
    awk '/^[^ ].*: [0-9]+ frames?, / { frames = $2 } /^  stats: / { s++; if ($0 !~ / nan=0 inf=0$/) bad++ }
        END { exit !(frames > 0 && s == frames && bad == 0) }' "$1"
}

# sel_maxrel A SELA B SELB: the largest |a - b| over the largest |a| of two
# selections (pvdump select=; empty: everything) of two streams, value by
# value: the value columns are the last one (real) or two (complex, the
# header's "re im"), the complex ones compared by modulus. Prints "nan"
# when nothing was compared: callers test it with lt, which refuses it.
sel_maxrel() {
    local sa=${2:+select=$2} sb=${4:+select=$4}
    paste -d'|' <(pvdump digits=17 $sa "$1") <(pvdump digits=17 $sb "$3") |
        awk -F'|' '$1 ~ /^# / && $1 !~ /^# frame/ { nv = ($1 ~ / re im$/) ? 2 : 1; next }
            !NF || $1 ~ /^#/ || $1 == "" { next }
            { na = split($1, a, " "); nb = split($2, b, " "); if (na != nb || !nv) { bad++; next }
              if (nv == 2) { dr = a[na - 1] - b[nb - 1]; di = a[na] - b[nb]
                             d = sqrt(dr * dr + di * di); x = sqrt(a[na - 1] * a[na - 1] + a[na] * a[na]) }
              else { d = a[na] - b[nb]; d = d < 0 ? -d : d; x = a[na] < 0 ? -a[na] : a[na] }
              n++; if (d > dm) dm = d; if (x > am) am = x }
            END { if (!n || bad || !am) print "nan"; else printf "%.3g\n", dm / am }'
}
