#!/usr/bin/env bash
# Streams through the inspection tools: round trips, validation, selection,
# output formats, and the behaviour on closed pipes and full disks.
suite=streams
. "$(dirname "$0")/lib.sh"

pvgen n1=4 d1=0.5 label1=f unit1=Hz n2=3 labels2=ux,uy,uz label2=component dtype=c128 \
    nframes=3 > c.pv
pvgen n1=5 o1=1 label1=x unit1=m nframes=2 > r.pv

# Recompressing and concatenating never changes what the frames hold.
pvcat compress=9 c.pv | pvcat | pvdump > a.txt
pvdump c.pv > b.txt
check recompress-roundtrip sh -c '[ -s a.txt ] && cmp -s a.txt b.txt'
run pvinfo brief=y compressed.pv
pvcat compress=9 c.pv > z.pv
run pvinfo brief=y z.pv
check deflate-shown has "$T/out" "deflate"
check cat-uncompressed-identical sh -c 'pvcat c.pv | cmp -s - c.pv'
pvcat c.pv r.pv > cr.pv && run pvinfo cr.pv
check cat-two-files has "$T/out" "cr.pv: 5 frames"
run pvcat frames=1,3-4 c.pv r.pv
[ "$rc" -eq 0 ] && pvinfo brief=y < "$T/out" | grep -c '^[0-9]' | grep -qx 3 &&
    pass cat-pick-frames || fail cat-pick-frames "status $rc"

# pvinfo: axes, history, statistics, summary.
run pvinfo c.pv
expect info-status 0
check info-axis-uniform has "$T/out" "axis 1: f          n=4      o=0 d=0.5 (to 1.5)  Hz"
check info-axis-names has "$T/out" "names=ux,uy,uz"
check info-history has "$T/out" "history: pvgen $(pvgen --version | awk '$2 == "(porovib)" { print $3 }') n1=4 "
check info-stats has "$T/out" "|z| min=0"
check info-summary has "$T/out" "c.pv: 3 frames, "
pvgen n1=4 func=nan > nan.pv && run pvinfo nan.pv
check info-nan-inf-counted has "$T/out" "nan=1 inf=1"

# A payload that the axes do not account for is a problem: exit 3.
pvgen n1=2 | pvcat 'set=n1=3' > bad_axes.pv
run pvinfo bad_axes.pv
expect info-axes-mismatch 3 "axes n1=3 give 3 elements but the payload holds 2"
check info-mismatch-in-summary has "$T/out" "1 problem"

# Damaged streams are errors naming the stream and the byte offset.
head -c 150 c.pv > cut.pv
run pvinfo cut.pv
expect info-truncated 3 "cut.pv: frame 0 at byte 0: truncated stream"
cp c.pv flip.pv && printf '\001' | dd of=flip.pv bs=1 seek=300 conv=notrunc status=none
run pvinfo flip.pv
expect info-crc 3 "CRC mismatch"
run pvcat flip.pv
expect cat-validates 3 "CRC mismatch"
run pvdump < cut.pv
expect dump-truncated 3 "<stdin>: frame 0 at byte 0: truncated stream"
echo 'hello world, no frames here........................' > text.pv
run pvinfo text.pv
expect info-bad-magic 3 "bad magic"

# pvdump text columns, selection, csv.
run pvdump select=component:uz frames=0 header=n c.pv
expect dump-select-status 0
check dump-select-values sh -c "printf '0 8 -8\n0.5 9 -9\n1 10 -10\n1.5 11 -11\n' | cmp -s - '$T/out'"
run pvdump select=component:uq c.pv
expect dump-select-unknown 2 "no 'uq' on axis 2 'component' (ux, uy, uz; or index 0..2)"
run pvdump select=depth:1 c.pv
expect dump-select-no-axis 3 "frame 0 has no axis 'depth'"
run pvdump select=f:3,2:1 frames=2 c.pv
check dump-select-index sh -c "grep -v '^#' '$T/out' | grep -qx '31 -31'"
run pvdump format=csv frames=1 polar=y r.pv
check dump-csv-header sh -c "head -1 '$T/out' | grep -qx 'x \[m\],value'"
check dump-csv-row sh -c "sed -n 2p '$T/out' | grep -qx '1,5'"
run pvdump frames=1 c.pv polar=y
check dump-header-units has "$T/out" "# f[Hz] component re im abs phase[rad]"
run pvdump frames=7 c.pv
expect dump-missing-frame 2 "the stream has only 3 frames"
run pvdump frames=x c.pv
expect dump-bad-frames 2 "frames=x"

# NumPy: the header bytes, and numpy.load when numpy is there.
run pvdump format=npy frames=0 c.pv
check npy-magic sh -c "head -c 8 '$T/out' | od -An -c | tr -s ' ' | grep -q '223 N U M P Y 001'"
check npy-dict sh -c "head -c 128 '$T/out' | grep -aqF \"{'descr': '<c16', 'fortran_order': False, 'shape': (3, 4,), }\""
check npy-size sh -c "[ \$(wc -c < '$T/out') -eq \$((128 + 12 * 16)) ]"
run pvdump format=npy c.pv
expect npy-stdout-one-frame 2 "format=npy on stdout holds one frame"
check npy-stdout-nothing-written sh -c "[ ! -s '$T/out' ]"
run pvdump format=npy out=arr select=component:uy c.pv
check npy-files sh -c "[ -f arr_000.npy ] && [ -f arr_001.npy ] && [ -f arr_002.npy ] && ! ls arr_*.tmp 2>/dev/null"
check npy-select-shape sh -c "head -c 128 arr_002.npy | grep -aqF \"'shape': (4,)\""
# NumPy reads what pvdump wrote: a test dependency (.ci/deps installs
# python3-numpy for the system's python3, PV_PYTHON names another), so a
# machine without it fails here rather than skipping the round trip.
py=${PV_PYTHON:-/usr/bin/python3}
if ! "$py" -c 'import numpy' 2>/dev/null; then
    fail npy-numpy-load "$py cannot import numpy: install python3-numpy (.ci/deps) or set PV_PYTHON"
else
    # pvgen's value at frame k, component c, sample i is 12 k + 4 c + i (imaginary part its
    # negative): uy (c = 1) of frame 2 is 28..31; and each file equals pvdump's text of its frame
    for k in 0 1 2; do pvdump select=component:uy frames=$k c.pv | awk '!/^#/ { print $2, $3 }' > uy$k.txt; done
    check npy-numpy-load "$py" -c "
import numpy as np
for k in range(3):
    a = np.load('arr_%03d.npy' % k)
    assert a.dtype == np.complex128 and a.shape == (4,), a
    want = [12 * k + 4 + i for i in range(4)]
    assert list(a.real) == want and list(a.imag) == [-x for x in want], (k, a)
    txt = np.loadtxt('uy%d.txt' % k)
    assert (txt[:, 0] == a.real).all() and (txt[:, 1] == a.imag).all(), (k, txt, a)
"
fi

# A reader that goes away ends the tool quietly; a full disk is an error.
pvgen n1=200000 > big.pv
pvdump big.pv 2>epipe.err | head -1 > /dev/null
st=${PIPESTATUS[0]}
{ [ "$st" -eq 0 ] || [ "$st" -eq 141 ]; } && [ ! -s epipe.err ] && pass epipe-dump-quiet ||
    fail epipe-dump-quiet "status $st, stderr: $(head -c 200 epipe.err)"
pvcat big.pv big.pv 2>epipe.err | head -c 10 > /dev/null
st=${PIPESTATUS[0]}
{ [ "$st" -eq 0 ] || [ "$st" -eq 141 ]; } && [ ! -s epipe.err ] && pass epipe-cat-quiet ||
    fail epipe-cat-quiet "status $st, stderr: $(head -c 200 epipe.err)"
if [ ! -w /dev/full ]; then
    fail full-dump "no writable /dev/full: the full-disk checks need it"
else
    run sh -c 'pvdump big.pv > /dev/full'
    expect full-dump 1 "pvdump: write error on <stdout>: No space left on device"
    run sh -c 'pvgen n1=10 > /dev/full'
    expect full-gen 1 "pvgen: write error on <stdout>: No space left on device"
    run sh -c 'pvcat c.pv > /dev/full'
    expect full-cat 1 "pvcat: write error on <stdout>"
    run sh -c 'pvinfo c.pv > /dev/full'
    expect full-info 1 "pvinfo: write error on <stdout>"
fi

# The fuzzing seeds through the tools: no crash, the right class of status.
corpus=$top/tests/fuzz/corpus/frame
n=0 bad=0
for f in "$corpus"/*; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    pvinfo "$f" >/dev/null 2>&1; st=$?
    case $(basename "$f") in
        ok_axes*) [ $st -eq 3 ] || bad=$((bad + 1)) ;;
        ok_*) [ $st -eq 0 ] || bad=$((bad + 1)) ;;
        bad_*) [ $st -eq 3 ] || bad=$((bad + 1)) ;;
    esac
done
[ $n -gt 0 ] && [ $bad -eq 0 ] && pass corpus-through-pvinfo || fail corpus-through-pvinfo "$bad of $n seeds gave the wrong status"
