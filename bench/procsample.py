#!/usr/bin/env python3
"""Samples CPU time and memory of every process started with `--domain N` until a given pid ends.

    procsample.py DOMAIN WATCH_PID OUT.json [--interval S] [--strace NAME:SECONDS:FILE]

Finds processes by their command line (/proc/*/cmdline holds "--domain" followed by N), reads
utime/stime (/proc/PID/stat), VmRSS/VmHWM and context switches (/proc/PID/status) every interval,
and writes per process: name (its --name argument, or "launcher"), user and system CPU seconds,
CPU share (CPU seconds over the wall time it was seen), peak RSS, context switches. With
--strace, attaches `strace -c -f` to the named process for SECONDS once it is seen (summary
to FILE). Only reads /proc; the bench never asserts on these figures.
"""
import json
import os
import subprocess
import sys
import time

TICK = os.sysconf("SC_CLK_TCK")


def cmdline(pid):
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read().split(b"\0")
    except OSError:
        return []


def name_of(args):
    a = [x.decode(errors="replace") for x in args if x]
    if "--name" in a and a.index("--name") + 1 < len(a):
        return a[a.index("--name") + 1]
    if "launch" in a:
        return "launcher"
    return os.path.basename(a[0]) if a else "?"


def read(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            st = f.read()
        fields = st[st.rindex(")") + 2:].split()
        ut, stt = int(fields[11]), int(fields[12])
        status = {}
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                k, _, v = line.partition(":")
                status[k] = v.strip()
        kb = lambda k: int(status.get(k, "0 kB").split()[0])
        return {"utime_s": ut / TICK, "stime_s": stt / TICK, "rss_kb": kb("VmRSS"), "hwm_kb": kb("VmHWM"),
                "threads": int(status.get("Threads", "0")),
                "vcsw": int(status.get("voluntary_ctxt_switches", "0")),
                "ivcsw": int(status.get("nonvoluntary_ctxt_switches", "0"))}
    except (OSError, ValueError, IndexError):
        return None


def main():
    domain, watch, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    interval = 0.25
    strace = None
    rest = sys.argv[4:]
    for i, a in enumerate(rest):
        if a == "--interval":
            interval = float(rest[i + 1])
        if a == "--strace":
            n, s, f = rest[i + 1].split(":")
            strace = {"name": n, "seconds": float(s), "file": f, "proc": None}
    want = [b"--domain", domain.encode()]
    procs = {}
    me = os.getpid()
    while True:
        now = time.monotonic()
        for d in os.listdir("/proc"):
            if not d.isdigit() or int(d) == me:
                continue
            pid = int(d)
            if pid not in procs:
                args = cmdline(pid)
                if not any(args[i:i + 2] == want for i in range(len(args) - 1)):
                    continue
                if args and os.path.basename(args[0].decode(errors="replace")) in ("procsample.py", "python3", "strace"):
                    continue
                procs[pid] = {"name": name_of(args), "first": now, "first_sample": None, "last": None}
            r = read(pid)
            if r is None:
                continue
            p = procs[pid]
            if p["first_sample"] is None:
                p["first_sample"] = r
                p["first"] = now
            p["last"] = r
            p["max_threads"] = max(p.get("max_threads", 0), r["threads"])
            p["last_t"] = now
            if strace and strace["proc"] is None and p["name"] == strace["name"] and now - p["first"] > 1.0:
                strace["proc"] = subprocess.Popen(
                    ["timeout", "-s", "INT", str(strace["seconds"]), "strace", "-c", "-f", "-o", strace["file"],
                     "-p", str(pid)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            os.kill(watch, 0)
            if open(f"/proc/{watch}/stat").read().split(")")[-1].split()[0] == "Z":
                break
        except OSError:
            break
        time.sleep(interval)
    if strace and strace["proc"] is not None:
        strace["proc"].wait()
    res = []
    for pid, p in procs.items():
        if p["last"] is None:
            continue
        wall = max(1e-9, p["last_t"] - p["first"])
        l, f = p["last"], p["first_sample"]
        cpu_u, cpu_s = l["utime_s"], l["stime_s"]
        res.append({"pid": pid, "name": p["name"], "seen_s": round(wall, 3), "user_s": cpu_u, "sys_s": cpu_s,
                    # share over the interval it was sampled (CPU since the first sample / wall)
                    "cpu_pct": round(100.0 * (cpu_u + cpu_s - f["utime_s"] - f["stime_s"]) / wall, 1),
                    "user_pct": round(100.0 * (cpu_u - f["utime_s"]) / wall, 1),
                    "sys_pct": round(100.0 * (cpu_s - f["stime_s"]) / wall, 1),
                    "rss_mb": round(l["rss_kb"] / 1024, 1), "peak_rss_mb": round(l["hwm_kb"] / 1024, 1),
                    "threads": p.get("max_threads", l["threads"]), "vcsw": l["vcsw"], "ivcsw": l["ivcsw"]})
    res.sort(key=lambda r: r["name"])
    with open(out, "w") as f:
        json.dump(res, f, indent=2)


if __name__ == "__main__":
    main()
