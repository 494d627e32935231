#!/usr/bin/env python3
"""An independent MiniSEED writer for the tests (tests/cli/test_pvimport.sh):
SEED 2.4 data records written field by field from the standard's layout with
Python's struct module, no libmseed: a 48-byte fixed header, blockette 1000,
INT32 big-endian samples, 512-byte records (112 samples each).

  write_mseed.py OUT RATE START_EPOCH SIGNAL [options]
  SIGNAL: sine:AMP_COUNTS:FREQ:SECONDS or pulse:AMP_COUNTS:FREQ:SECONDS (a Ricker pulse at the middle)
  options: --gap RECORD (skip one record's worth of time before it), --overlap RECORD,
           --rate-change RECORD NEWRATE, --channel NET_STA_LOC_CHA, --second-channel CHA
"""
import math
import struct
import sys
import time

PER = (512 - 64) // 4


def btime(t):
    tm = time.gmtime(math.floor(t))
    frac = int(round((t - math.floor(t)) * 10000))
    return struct.pack(">HHBBBBH", tm.tm_year, tm.tm_yday, tm.tm_hour, tm.tm_min, tm.tm_sec, 0, frac)


def rate_fields(rate):
    if rate >= 1 and rate == int(rate):
        return int(rate), 1
    return -int(round(1 / rate)), 1


def record(seq, net, sta, loc, cha, t, rate, samples):
    fac, mult = rate_fields(rate)
    hdr = b"%06dD " % seq
    hdr += sta.ljust(5).encode() + loc.ljust(2).encode() + cha.ljust(3).encode() + net.ljust(2).encode()
    hdr += btime(t)
    hdr += struct.pack(">HhhBBBBiHH", len(samples), fac, mult, 0, 0, 0, 1, 0, 64, 48)
    b1000 = struct.pack(">HHBBBB", 1000, 0, 3, 1, 9, 0)
    body = hdr + b1000
    body += b"\0" * (64 - len(body))
    body += struct.pack(">%di" % len(samples), *samples)
    return body + b"\0" * (512 - len(body))


def signal(spec, rate):
    kind, amp, freq, secs = spec.split(":")
    amp, freq, secs = float(amp), float(freq), float(secs)
    n = int(round(secs * rate))
    out = []
    for i in range(n):
        t = i / rate
        if kind == "sine":
            x = amp * math.sin(2 * math.pi * freq * t)
        else:
            u = (math.pi * freq * (t - secs / 2)) ** 2
            x = amp * (1 - 2 * u) * math.exp(-u)
        out.append(int(round(x)))
    return out


def main(argv):
    out, rate, start, spec = argv[1], float(argv[2]), float(argv[3]), argv[4]
    opts = argv[5:]
    net, sta, loc, cha = "XX", "TEST", "00", "HHZ"
    gap = overlap = change = -1
    newrate = rate
    chans = []
    i = 0
    while i < len(opts):
        o = opts[i]
        if o == "--gap":
            gap = int(opts[i + 1]); i += 2
        elif o == "--overlap":
            overlap = int(opts[i + 1]); i += 2
        elif o == "--rate-change":
            change, newrate = int(opts[i + 1]), float(opts[i + 2]); i += 3
        elif o == "--channel":
            net, sta, loc, cha = opts[i + 1].split("_"); i += 2
        elif o == "--second-channel":
            chans.append(opts[i + 1]); i += 2
        else:
            raise SystemExit("unknown option " + o)
    x = signal(spec, rate)
    with open(out, "wb") as f:
        seq = 1
        for c in [cha] + chans:
            t, r = start, rate
            for k in range(0, len(x), PER):
                rec = k // PER
                if rec == gap:
                    t += PER / r
                if rec == overlap:
                    t -= PER / r / 2
                if rec == change:
                    r = newrate
                part = x[k:k + PER]
                f.write(record(seq, net, sta, loc, c, t, r, part))
                seq += 1
                t += len(part) / r


if __name__ == "__main__":
    main(sys.argv)
