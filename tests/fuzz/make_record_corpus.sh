#!/usr/bin/env bash
# Regenerates the seed corpora of the measured-record harnesses in
# tests/fuzz/corpus/{csv,wav,mseed,npy}/ (ok_* accepted, bad_* refused; the
# replay test checks both in `make check`), from sox, NumPy, the independent
# MiniSEED writer (tests/record/write_mseed.py) and libmseed's msrepack.
# Seeds stay under 4 KiB, the fuzzer's input limit. Inputs the fuzzer found
# and kept (ok_fz_*, bad_fz_*) are left alone.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
c=$top/tests/fuzz/corpus
w=$top/tests/record/write_mseed.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$c"/{csv,wav,mseed,npy}

# ---- csv ----
d=$c/csv
printf 't [s],vz [mm/s]\n0,1\n0.01,2\n0.02,-1\n' > "$d/ok_time_units.csv"
printf '# a comment\n\nt\tvz\tvy\n0\t1\t2\n# inside\n0.001\t3\t4\n0.002\t5\t6\n' > "$d/ok_tabs_comments.csv"
printf 'time;az\n0.5;1e-3\n0.75;2e-3\n1.0;3E-3\n' > "$d/ok_semicolon.csv"
printf 't[ms] vz\n0 1\n2 2\n4 3\n' > "$d/ok_blanks_ms.csv"
printf 't,vz\n0,1\n0.01,2\n0.03,3\n' > "$d/bad_gap.csv"
printf 't,vz\n0,1\n0.01,2\n0.01,3\n' > "$d/bad_overlap.csv"
printf 't,vz\n0,1\n0.01,2\n0.0115,3\n' > "$d/bad_rate_change.csv"
printf 't,vz\n0,1\n0.01,x\n' > "$d/bad_word.csv"
printf 't,vz\n0,1\n' > "$d/bad_one_row.csv"
printf '0,1\n0.01,2\n' > "$d/bad_no_header.csv"
printf 't,t\n0,1\n' > "$d/bad_two_time.csv"
printf 'vz,ux\n1,2\n3,4\n' > "$d/bad_no_rate.csv"

# ---- wav (libsndfile) ----
d=$c/wav
sox -D -n -r 100 -b 16 -e signed-integer "$d/ok_pcm16.wav" synth 0.2 sine 10
sox -D -n -r 200 -b 24 -c 2 -e signed-integer "$d/ok_pcm24_stereo.wav" synth 0.1 sine 10
sox -D -n -r 100 -b 32 -e floating-point "$d/ok_float32.wav" synth 0.2 sine 10
sox -D -n -r 100 -b 16 "$d/ok_pcm16.flac" synth 0.5 sine 10
head -c 60 "$d/ok_pcm16.wav" > "$d/bad_truncated.wav"
head -c 44 "$d/ok_pcm16.wav" > "$d/bad_header_only.wav"
printf 'RIFF\377\377\377\177WAVEfmt \020\0\0\0' > "$d/bad_short_fmt.wav"
printf 'not a sound file at all\n' > "$d/bad_text.wav"

# ---- mseed (libmseed) ----
d=$c/mseed
python3 "$w" "$d/ok_int32.mseed" 100 1766664000 sine:1000:10:1
python3 "$w" "$d/ok_two_channels.mseed" 100 1766664000 sine:1000:10:1 --second-channel HHN
python3 "$w" "$tmp/long.mseed" 100 1766664000 pulse:100000:5:2.2
cc -o "$tmp/msrepack" /usr/share/doc/libmseed-dev/examples/msrepack.c $(pkg-config --cflags --libs mseed)
"$tmp/msrepack" -R 512 -E 11 -o "$d/ok_steim2.mseed" "$tmp/long.mseed" >/dev/null 2>&1
"$tmp/msrepack" -R 512 -E 10 -o "$d/ok_steim1.mseed" "$d/ok_int32.mseed" >/dev/null 2>&1
python3 "$w" "$d/bad_gap.mseed" 100 1766664000 sine:1000:10:3 --gap 2
python3 "$w" "$d/bad_overlap.mseed" 100 1766664000 sine:1000:10:3 --overlap 1
python3 "$w" "$d/bad_rate.mseed" 100 1766664000 sine:1000:10:3 --rate-change 1 50
head -c 700 "$d/ok_two_channels.mseed" > "$d/bad_truncated.mseed"
{ printf '000001D '; head -c 504 /dev/zero; } > "$d/bad_zero_header.mseed"

# ---- npy ----
d=$c/npy
/usr/bin/python3 - "$d" <<'PY'
import sys
import numpy as np
d = sys.argv[1]
np.save(d + "/ok_f8.npy", np.sin(np.arange(50) / 3.0))
np.save(d + "/ok_f4_two.npy", np.ones((20, 2), dtype=np.float32))
np.save(d + "/ok_i2_big.npy", np.arange(30, dtype=">i2"))
np.save(d + "/ok_i8.npy", np.arange(10, dtype="<i8").reshape(5, 2))
np.save(d + "/bad_fortran.npy", np.asfortranarray(np.zeros((4, 2))))
np.save(d + "/bad_complex.npy", np.zeros(5, dtype=np.complex128))
np.save(d + "/bad_3d.npy", np.zeros((2, 2, 2)))
np.save(d + "/bad_one.npy", np.zeros(1))
with open(d + "/ok_f8.npy", "rb") as f:
    b = f.read()
open(d + "/bad_truncated.npy", "wb").write(b[:200])
open(d + "/bad_magic.npy", "wb").write(b"\x93NUMPZ" + b[6:])
PY
