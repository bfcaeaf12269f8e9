#!/usr/bin/env python3
"""Stamps the launcher's progress line ("launch: t 12.34 s ...", \r-separated on stderr) with the
wall clock as it arrives; writes "wall_s sim_t_s" lines (wall_s on the monotonic clock, from this
script's start) to ARGV[1] and the raw stream to ARGV[2]. bench/run uses the first and last of
them for the steady-state lockstep real-time factor, without the start-up and shutdown that
metrics.json's wall_time_s includes.

    launcher ... 2> >(progress_stamp.py STAMPS.txt STDERR.log)"""
import re
import sys
import time

t0 = time.monotonic()
pat = re.compile(rb"launch: t\s+([0-9.]+) s")
buf = b""
out = open(sys.argv[1], "w")
raw = open(sys.argv[2], "wb")
while True:
    chunk = sys.stdin.buffer.read1(4096)
    if not chunk:
        break
    now = time.monotonic() - t0
    raw.write(chunk)
    buf += chunk
    pos = 0
    for m in pat.finditer(buf):
        out.write(f"{now:.4f} {float(m.group(1)):.4f}\n")
        pos = m.end()
    buf = buf[pos:][-300:]
out.close()
raw.close()
