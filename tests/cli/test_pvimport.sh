#!/usr/bin/env bash
# pvimport and pvexport (docs/MEASURED.md) on files this project did not
# write: a WAV from sox, MiniSEED from an independent writer (Python's
# struct, tests/record/write_mseed.py) and from libmseed's own example
# program (msrepack, built here from libmseed-doc) in Steim-2, a .npy from
# NumPy; each with a known sine or pulse gives the measures (KB_Fmax,
# KB_FT2, v_w, VDV, VdB) and band levels of the same signal generated here
# as text. Then the refusals (gaps, overlaps, rate changes, truncated,
# hostile files: one line each), clipping, the round trips through every
# export format, and a 1-hour record at 1 kHz in bounded memory.
suite=pvimport
. "$(dirname "$0")/lib.sh"

# Test dependencies: missing ones fail, never skip (.ci/deps installs them).
for need in sox python3 cc /usr/bin/time; do
    command -v "$need" >/dev/null || fail "dependency/$need" "not installed (bash .ci/deps)"
done
# NumPy is Debian's python3-numpy, for Debian's python3 (another python3 may come first on PATH)
PYNP=/usr/bin/python3
$PYNP -c 'import numpy' 2>/dev/null || fail dependency/python3-numpy "not installed for $PYNP (bash .ci/deps)"
msrepack_src=/usr/share/doc/libmseed-dev/examples/msrepack.c
[ -f "$msrepack_src" ] || fail dependency/libmseed-doc "no $msrepack_src (bash .ci/deps)"
writer=$top/tests/record/write_mseed.py

# measures A.pv B.pv TOL: passage measures within TOL relative, and the band
# levels within 40 dB of the strongest within max(10 TOL, 1e-4) dB.
measures() {
    pvstat measure=passage format=text "$1" > ma.txt && pvstat measure=passage format=text "$2" > mb.txt &&
        pvstat measure=bands format=text "$1" > ba.txt && pvstat measure=bands format=text "$2" > bb.txt || return 1
    paste -d'|' <(grep -v '^#' ma.txt) <(grep -v '^#' mb.txt) | awk -F'|' -v tol="$3" "$AWK_NUM"'
        { na = split($1, a, " "); nb = split($2, b, " "); n++
          for (i = 7; i <= na; i++) { if (i == 9) continue; x = num(a[i]); y = num(b[i])
            d = x - y; if (d < 0) d = -d; s = x < 0 ? -x : x; if (s > 0 && d / s > m) m = d / s } }
        END { exit !(nonnum == 0 && n > 0 && m <= tol) }' || { echo "passage: $(tail -1 ma.txt) | $(tail -1 mb.txt)" >&2; return 1; }
    paste -d'|' <(grep -v '^#' ba.txt) <(grep -v '^#' bb.txt) | awk -F'|' -v tol="$3" "$AWK_NUM"'
        function lev(x) { return x == "-inf" ? -999 : num(x) }
        { split($1, a, " "); split($2, b, " "); L[++n] = lev(a[3]); M[n] = lev(b[3]); if (L[n] > top) top = L[n] }
        END { t = 10 * tol < 1e-4 ? 1e-4 : 10 * tol
              for (i = 1; i <= n; i++) if (L[i] > top - 40) { k++; d = L[i] - M[i]; if (d < 0) d = -d; if (d > m) m = d }
              exit !(nonnum == 0 && k > 0 && m <= t) }'
}

# The reference: a 20 Hz sine of 2 mm/s for 8 s at 1 kHz, written here as text.
awk 'BEGIN { pi = atan2(0, -1); print "t [s],vz [mm/s]"
             for (i = 0; i < 8000; i++) printf "%.3f,%.17g\n", i / 1000, 2 * sin(2 * pi * 20 * i / 1000) }' > ref.csv
run pvimport receiver=y16:z0 ref.csv
cp out ref.pv
expect csv-reference 0
pvinfo ref.pv > info.txt
check csv-frame-as-pvifft sh -c "grep -q 'axis 1: t *n=8000 *o=0 d=0.001' info.txt && grep -q 'names=y16:z0' info.txt &&
    grep -q 'record.file=ref.csv' info.txt && grep -q 'receivers.y=16' info.txt"

# sox: 24-bit, no dither, half of full scale = 2 mm/s with scale=4 (mm/s per full scale)
sox -D -n -r 1000 -b 24 -e signed-integer sine.wav synth 8 sine 20 vol 0.5 2>/dev/null
run pvimport map=1:vz@y16:z0 unit=mm/s scale=4 sine.wav
cp out sox.pv
expect sox-wav-imports 0
check sox-wav-measures-equal-the-reference measures ref.pv sox.pv 2e-6

# MiniSEED from the independent writer: INT32 counts, 1e9 counts per m/s
python3 "$writer" int32.mseed 1000 1766664000 sine:2000000:20:8
run pvimport map=HHZ:vz@y16:z0 gain=1e9 int32.mseed
cp out int32.pv
expect mseed-int32-imports 0
check mseed-int32-measures-equal-the-reference measures ref.pv int32.pv 1e-6
pvinfo int32.pv > info.txt
check mseed-origin-in-metadata sh -c "grep -q 'record.start=2025-12-25T12:00:00.000000Z' info.txt &&
    grep -q 'record.format=mseed 32 bit integers' info.txt && grep -q 'record.channels=XX_TEST_00_HHZ:vz@y16:z0' info.txt"
# ... repacked into Steim-2 by libmseed's own example program
cc -o msrepack "$msrepack_src" $(pkg-config --cflags --libs mseed) 2>cc.err || fail msrepack-builds "$(head -3 cc.err)"
./msrepack -R 512 -E 11 -o steim2.mseed int32.mseed >/dev/null 2>&1
run pvimport map=HHZ:vz@y16:z0 gain=1e9 steim2.mseed
cp out steim2.pv
expect mseed-steim2-imports 0
check mseed-steim2-measures-equal-the-reference measures ref.pv steim2.pv 1e-6
check mseed-steim2-decoded sh -c "pvinfo steim2.pv | grep -q 'STEIM 2'"
# a Ricker pulse (a passage-like transient) against the same pulse as text
python3 "$writer" pulse.mseed 1000 1766664000 pulse:3000000:25:6
awk 'BEGIN { pi = atan2(0, -1); print "t,vz"
             for (i = 0; i < 6000; i++) { u = (pi * 25 * (i / 1000 - 3)) ^ 2; x = 3000000 * (1 - 2 * u) * exp(-u)
                 printf "%.3f,%.17g\n", i / 1000, (x < 0 ? -int(-x + 0.5) : int(x + 0.5)) * 1e-9 } }' > pulse.csv
pvimport receiver=y16:z0 pulse.csv > pulse_ref.pv
pvimport map=HHZ:vz@y16:z0 gain=1e9 pulse.mseed > pulse.pv
check mseed-pulse-measures-equal-the-reference measures pulse_ref.pv pulse.pv 1e-9

# NumPy: channel 1 the velocity (mm/s), channel 2 its acceleration (m/s^2), integrated
$PYNP - <<'EOF'
import numpy as np
t = np.arange(8000) / 1000.0
w = 2 * np.pi * 20
np.save("two.npy", np.stack([2 * np.sin(w * t), 2e-3 * w * np.cos(w * t)], axis=1))
np.save("bad_f.npy", np.asfortranarray(np.zeros((10, 2))))
np.save("bad_c.npy", np.zeros(10, dtype=np.complex128))
EOF
run pvimport map=1:vz@y16:z0,2:vz@y32:z0 unit=mm/s,m/s^2 rate=1kHz two.npy
cp out npy.pv
expect npy-imports 0
check npy-velocity-equals-the-reference lt "$(sel_maxrel npy.pv receiver:y16:z0 ref.pv receiver:y16:z0)" 1e-12
pvstat measure=passage format=text npy.pv > np.txt
k16=$(field np.txt '$2 == "y16:z0"' 7)
k32=$(field np.txt '$2 == "y32:z0"' 7)
v16=$(field np.txt '$2 == "y16:z0"' 14)
v32=$(field np.txt '$2 == "y32:z0"' 14)
check integrated-acceleration-kbfmax near "$(calc 'a / b - 1' a="$k32" b="$k16")" 0 2e-3
check integrated-acceleration-vdb near "$v32" "$v16" 0.02
check npy-conversion-in-metadata sh -c "pvinfo npy.pv | grep -q 'record.conversion=vz as recorded, vz integrated'"

# pvassess takes a measured passage in a timetable beside a prediction
pvimport map=HHZ:vz@y16:z0 gain=1e9 hydraulic=measured int32.mseed > m1.pv
cat > line.tt <<'EOF'
passage train=measured speed=100km/h day=20 night=2 history=m1.pv name=measured
EOF
run pvassess timetable=line.tt
expect pvassess-reads-a-measured-passage 0
check pvassess-measured-kbfmax sh -c "grep -q 'y16:z0' out"

# ---- refusals: one line naming the file and where, nothing written
awk 'NR == 1001 { next } { print }' ref.csv > gap.csv
refuse csv-gap 3 'gap.csv:1001: a gap of 0.001 s (1 samples) after 0.998 s' pvimport receiver=y16:z0 gap.csv
awk 'NR == 1001 { print; print; next } { print }' ref.csv > overlap.csv
refuse csv-overlap 3 'overlap.csv:1002: the time 0.999 s does not follow' pvimport receiver=y16:z0 overlap.csv
awk 'NR > 1 && NR <= 3 { print; next } NR > 3 { split($0, f, ","); printf "%.4f,%s\n", f[1] * 1.2, f[2]; next } { print }' ref.csv > rate.csv
refuse csv-rate-change 3 'rate.csv:' pvimport receiver=y16:z0 rate.csv
printf 'vz\n1\n2\n' > norate.csv
refuse csv-needs-a-rate 2 'give rate=' pvimport receiver=y16:z0 norate.csv
printf 'vz,ux\n1,2\n3\n' > short.csv
refuse csv-short-row 3 'short.csv:3: 1 fields where the header has 2' pvimport rate=100 receiver=y1:z0 short.csv
# numbers go through the project's one decimal reader (issue 21, item 4): strtod took 0x10 as 16
printf 'vz\n1\n0x10\n3\n' > hexval.csv
refuse csv-hex-value 3 "hexval.csv:3: column 1 ('0x10') is not a decimal number" pvimport rate=100 receiver=y1:z0 hexval.csv
printf 'vz\n1\n2\n1e400\n' > rangeval.csv
refuse csv-out-of-range-value 3 "rangeval.csv:4: column 1 ('1e400') is not a finite number" pvimport rate=100 receiver=y1:z0 rangeval.csv
printf 'vz\n1\n2\n3\n' > plain.csv
refuse map-hex-receiver 2 "receiver 'y0x10:z0' is not y<Y>:z<Z>" pvimport rate=100 map=vz:vz@y0x10:z0 plain.csv
printf 't,vz\n0,1\n0.001,x2\n' > word.csv
refuse csv-not-a-number 3 "word.csv:3: column 2 ('x2') is not a decimal number" pvimport receiver=y1:z0 word.csv
printf '0,1\n0.001,2\n' > noheader.csv
refuse csv-no-header 3 'the first line holds numbers' pvimport rate=1000 receiver=y1:z0 noheader.csv
printf 't,vz\n0,1\n0.001,1e999\n' > inf.csv
refuse csv-infinite 3 'not a finite number' pvimport receiver=y1:z0 inf.csv
python3 "$writer" gap.mseed 1000 1766664000 sine:1000:20:4 --gap 5
refuse mseed-gap 3 'gap.mseed: record 6: a gap of 112.0 samples at 2025-12-25T12:00:00.560000Z' pvimport map=HHZ:vz@y1:z0 gap.mseed
python3 "$writer" ovl.mseed 1000 1766664000 sine:1000:20:4 --overlap 5
refuse mseed-overlap 3 'an overlap of 56.0 samples' pvimport map=HHZ:vz@y1:z0 ovl.mseed
python3 "$writer" rc.mseed 1000 1766664000 sine:1000:20:4 --rate-change 5 500
refuse mseed-rate-change 3 'the sample rate changes from 1000 to 500 Hz' pvimport map=HHZ:vz@y1:z0 rc.mseed
head -c 3000 int32.mseed > trunc.mseed
refuse mseed-truncated 3 'trunc.mseed: record' pvimport map=HHZ:vz@y1:z0 trunc.mseed
head -c 20000 sine.wav > trunc.wav
refuse wav-truncated 3 'trunc.wav: truncated' pvimport map=1:vz@y1:z0 trunc.wav
head -c 5000 two.npy > trunc.npy
refuse npy-truncated 3 'trunc.npy: truncated' pvimport map=1:vz@y1:z0 rate=1000 trunc.npy
refuse npy-fortran 3 'fortran_order is not False' pvimport map=1:vz@y1:z0 rate=1000 bad_f.npy
refuse npy-complex 3 "dtype is not one of" pvimport map=1:vz@y1:z0 rate=1000 bad_c.npy
refuse npy-needs-a-rate 2 'give rate=' pvimport map=1:vz@y1:z0 two.npy
head -c 4096 /dev/urandom > noise.wav
refuse wav-hostile 3 'noise.wav: ' pvimport map=1:vz@y1:z0 noise.wav
{ printf 'RIFF\377\377\377\177WAVEfmt '; head -c 200 /dev/zero; } > hdr.wav
refuse wav-hostile-header 3 'hdr.wav: ' pvimport map=1:vz@y1:z0 hdr.wav
{ printf '000001D '; head -c 4000 /dev/urandom; } > noise.mseed
refuse mseed-hostile 3 'noise.mseed' pvimport map=HHZ:vz@y1:z0 noise.mseed
refuse unknown-format 2 'cannot tell the format' pvimport map=1:vz@y1:z0 /dev/null
refuse map-unknown-channel 2 "has no channel 'EHZ' (it has: XX_TEST_00_HHZ)" pvimport map=EHZ:vz@y1:z0 int32.mseed
refuse map-incomplete 2 'map= gives 2 channels for 2 components at 2 receivers' \
    pvimport map=1:vz@y16:z0,2:vy@y32:z0 unit=mm/s rate=1000 two.npy
refuse unit-mismatch 2 'channel 1 in Pa cannot be vz' pvimport map=1:vz@y1:z0 unit=Pa rate=1000 two.npy
refuse start-past-end 2 'start=9 s is past the record' pvimport map=1:vz@y1:z0 start=9 sine.wav
refuse highpass-above-rate 2 'highpass=' pvimport map=2:vz@y1:z0 unit=m/s^2 highpass=300 rate=1000 two.npy

# clipping: a sine at twice full scale (sox clips it) is reported (warn) or refused (error)
sox -D -n -r 1000 -b 16 -e signed-integer square.wav synth 2 sine 20 vol 2 2>/dev/null
run pvimport map=1:vz@y1:z0 square.wav
check clipped-is-a-warning sh -c "[ $rc -eq 0 ] && grep -q 'samples at or beyond full scale' err &&
    pvinfo out | grep -q 'record.clipped=[1-9]'"
refuse clipped-is-an-error 3 'channel 1 is clipped at' pvimport map=1:vz@y1:z0 clip=error square.wav

# ---- export round trips: float formats exactly, integer ones to a code
for spec in "wav float64" "mseed float64" "wav float32" "mseed float32" "wav pcm24" "flac pcm24" "flac pcm16" \
            "mseed int32" "mseed steim2" "mseed steim1"; do
    set -- $spec
    case $2 in pcm16) sc=2e-2 ;; pcm24|float32) sc=1e-2 ;; *) sc=1 ;; esac
    case $2 in int32|steim*) g=1e9 ;; *) g=1 ;; esac
    case $1 in mseed) ch=XX_PV_00_FHZ ;; *) ch=1 ;; esac
    # half a code over the peak's share of full scale (0.1 for pcm16, 0.2 for pcm24); int32 and Steim: a count of 2e6
    case $2 in float64) tol=0 ;; float32) tol=1e-7 ;; pcm16) tol=1.6e-4 ;; pcm24) tol=3.1e-7 ;; *) tol=3e-7 ;; esac
    rm -f rt.$1
    run pvexport out=rt.$1 encoding=$2 scale=$sc gain=$g steim2.pv
    if [ "$rc" -ne 0 ]; then fail "round-trip/$1-$2" "pvexport: $(head -c 300 err)"; continue; fi
    pvimport map=$ch:vz@y16:z0 scale=$sc gain=$g rt.$1 > rt.pv 2>/dev/null
    d=$(sel_maxrel steim2.pv "" rt.pv "")
    if [ "$tol" = 0 ]; then check "round-trip/$1-$2-exact" test "$d" = 0; else check "round-trip/$1-$2" lt "$d" "$tol"; fi
done
check round-trip/mseed-keeps-the-start sh -c "pvexport out=st.mseed steim2.pv && pvimport map=FHZ:vz@y16:z0 st.mseed |
    pvinfo | grep -q 'record.start=2025-12-25T12:00:00.000000Z'"
refuse export-beyond-pcm 2 'beyond the pcm16 full scale' pvexport out=x.wav encoding=pcm16 gain=1000 steim2.pv
check export-leaves-no-file test ! -e x.wav
refuse export-beyond-int32 2 'beyond the int32 full scale' pvexport out=x.mseed encoding=int32 gain=1e13 steim2.pv
check export-leaves-no-mseed test ! -e x.mseed
refuse flac-is-integer 2 'FLAC holds pcm16 or pcm24' pvexport out=x.flac encoding=float32 steim2.pv

# ---- a 1-hour record at 1 kHz in bounded memory (peak RSS, not time). The
# bounds hold for the release build; under ASan the shadow memory and the
# quarantine of freed blocks (256 MB) grow the RSS with every frame freed,
# so the sanitizer run checks the same pipeline without them.
sox -D -n -r 1000 -b 24 -e signed-integer hour.wav synth 3600 sine 20 vol 0.5 2>/dev/null
# rss_below NAME KB: the last /usr/bin/time -v run's peak RSS below KB kB
rss_below() {
    local rss
    rss=$(awk -F': ' '/Maximum resident/ { print $2 }' time.txt)
    case ${PV_BIN:-} in
    *asan*) check "$1-runs-under-asan" isnum "$rss" ;;
    *) check "$1-rss-below-$(($2 / 1024))MB" lt "$rss" "$2" ;;
    esac
}
/usr/bin/time -v pvimport map=1:vz@y16:z0 unit=mm/s scale=4 hour.wav > hour.pv 2> time.txt
frames=$(pvinfo hour.pv | awk '/frames?, / { print $2 }' | tail -1)
check hour-imports-in-60-frames test "$frames" = 60
rss_below hour-import 24576
/usr/bin/time -v pvstat measure=passage format=text hour.pv > hour.txt 2> time.txt
rss_below hour-measure 49152
check hour-measured-per-frame test "$(grep -ac '^vz ' hour.txt)" = 60
/usr/bin/time -v pvexport out=hour.mseed encoding=steim2 gain=1e9 hour.pv 2> time.txt
rss_below hour-export 24576
/usr/bin/time -v pvimport map=FHZ:vz@y16:z0 gain=1e9 hour.mseed 2> time.txt | pvstat measure=passage format=text > hour2.txt
rss_below hour-mseed-import 24576
k1=$(awk '!/^#/ { print $7; exit }' hour.txt)
k2=$(awk '!/^#/ { print $7; exit }' hour2.txt)
check hour-mseed-round-trip-kbfmax near "$(calc 'a / b - 1' a="$k2" b="$k1")" 0 1e-6

# docs/MEASURED.md documents every parameter of both tools as `name=`
for t in pvimport pvexport; do
    missing="" n=0
    "$t" -h > help.txt || { fail "params-documented/$t" "$t -h failed"; continue; }
    for p in $(<help.txt awk '/^parameters/ { on = 1; getline; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }'); do
        n=$((n + 1))
        grep -qF -- "\`$p=" "$top/docs/MEASURED.md" || missing="$missing $p"
    done
    [ "$n" -gt 10 ] && [ -z "$missing" ] && pass "params-documented/$t" || fail "params-documented/$t" "missing:$missing (of $n)"
done
