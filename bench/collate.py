#!/usr/bin/env python3
"""Collates one bench/run work directory into a Markdown table (stdout) and a results JSON.

    collate.py WORK_DIR OUT.json COMMAND RT_SCENARIO LS_SCENARIO

Every figure comes with the anchor it is compared to in the same run, as a ratio. Nothing here
asserts a timing: the aims are printed next to the figures as "met"/"missed" notes only."""
import datetime
import json
import os
import platform
import re
import sqlite3
import statistics
import subprocess
import sys

work, out_path, command, rt_scenario, ls_scenario = sys.argv[1:6]
BUDGET_NS = 1.95e6  # 512 Hz loop period (1/512 s = 1.953 ms), the thesis's budget for one solve


def load(name, default=None):
    try:
        with open(os.path.join(work, name)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return default


def fmt(v, digits=1):
    if v is None or (isinstance(v, float) and v != v):
        return "n/a"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.{digits}f}"


def machine():
    model = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"nproc": os.cpu_count(), "cpu": model, "kernel": platform.release(),
            "load_avg_at_end": os.getloadavg()}


res = {"date": datetime.date.today().isoformat(), "time": datetime.datetime.now().isoformat(timespec="seconds"),
       "command": command, "machine": machine()}
lines = []
P = lines.append

# 1. Solve time ------------------------------------------------------------------------------------
gb = {}
for b in ("bench_guidance", "bench_plant_indi", "bench_estimator"):
    d = load(f"{b}.json", {"benchmarks": []})
    for x in d["benchmarks"]:
        if x.get("run_type") != "aggregate":
            continue
        name = x["run_name"].removeprefix("BM_")
        e = gb.setdefault(name, {"repetitions": x["repetitions"]})
        e[x["aggregate_name"] + "_ns"] = x["real_time"]
        e[x["aggregate_name"] + "_cpu_ns"] = x["cpu_time"]
        if "evaluations" in x and x["aggregate_name"] == "mean":
            e["evaluations"] = x["evaluations"]
p99 = load("p99.json", {})
res["solve"] = {"google_benchmark": gb, "per_call": p99}
prod = gb.get("FullSolveClosedForm", {})
bis = gb.get("FullSolveBisectionBaseline", {})
P("## 1. Solve time (ns; mean/median: Google Benchmark over repetitions, wall time; p99: per-call timing, "
  f"{p99.get('clock_overhead', {}).get('calls', '?')} single calls, clock overhead included)")
P("")
P("| case | mean | median | p99 (per call) | evaluations | anchor | ratio |")
P("|---|---|---|---|---|---|---|")
ratios = {}
rows = [("FullSolveClosedForm", "full solve, production closed form"),
        ("FullSolveBisectionBaseline", "full solve, thesis Algorithm 1 bisection"),
        ("FullSolveCompensated", "full solve + transition compensation"),
        ("BangBangControllerUpdate", "bang-bang controller update (solve + outputs)"),
        ("PidUpdate", "PID update"),
        ("IndiUpdate", "INDI update"),
        ("PlantStepRk4", "plant RK4 step"),
        ("EstimatorUpdate", "estimator update (IMU predict, mocap every 4th)")]
for key, label in rows:
    g = gb.get(key)
    if not g:
        continue
    med = g.get("median_ns")
    pc = p99.get(key, {})
    ev = g.get("evaluations")
    budget = BUDGET_NS / med if med else None
    ratios[key] = {"budget_over_median": budget}
    P(f"| {label} | {fmt(g.get('mean_ns'))} | {fmt(med)} | {fmt(pc.get('p99_ns'))} | "
      f"{fmt(ev, 0) if ev is not None else ''} | 1.95 ms budget | {fmt(budget, 0)}x |")
    if key == "FullSolveClosedForm" and bis.get("median_ns"):
        r = bis["median_ns"] / med
        ratios[key]["bisection_over_production"] = r
        P(f"| (same) | | | | | bisection baseline median | {fmt(r, 1)}x faster |")
co = p99.get("clock_overhead", {})
P(f"| steady_clock pair (per-call overhead) | {fmt(co.get('mean_ns'))} | {fmt(co.get('median_ns'))} | "
  f"{fmt(co.get('p99_ns'))} | | | |")
res["solve"]["ratios"] = ratios
pm = prod.get("median_ns")
aims = []
if pm:
    aims.append(("full solve median <= 1 us", f"{fmt(pm)} ns", pm <= 1000))
    aims.append((">= 100x faster than 1.95 ms", f"{fmt(BUDGET_NS / pm, 0)}x", BUDGET_NS / pm >= 100))

# 2. One DDS hop ------------------------------------------------------------------------------------
P("")
P("## 2. One DDS hop (us, one way, StateEstimate at 512 Hz, sensor profile, two processes)")
P("")


def ddsperf(path):
    rows = []
    try:
        for line in open(path):
            m = re.search(r"size (\d+) mean ([0-9.]+)us min ([0-9.]+)us 50% ([0-9.]+)us 90% ([0-9.]+)us "
                          r"99% ([0-9.]+)us max ([0-9.]+)us cnt (\d+)", line)
            if m:
                rows.append({"mean": float(m[2]), "p50": float(m[4]), "p99": float(m[6]), "max": float(m[7]),
                             "cnt": int(m[8])})
    except OSError:
        return None
    rows = [r for r in rows if r["cnt"] > 0]
    if not rows:
        return None
    return {"intervals": len(rows), "roundtrips": sum(r["cnt"] for r in rows),
            "rtt_p50_us": statistics.median(r["p50"] for r in rows),
            "rtt_p99_us": max(r["p99"] for r in rows), "rtt_max_us": max(r["max"] for r in rows),
            "per_second": rows}


cy = ddsperf(os.path.join(work, "ddsperf_ping.txt"))
hops = {"default": load("hop_default.json"), "udpv4": load("hop_udpv4.json"), "cyclone_ddsperf": cy}
res["dds_hop"] = hops
cy_oneway = cy["rtt_p50_us"] / 2 if cy else None
P("| path | samples | lost | p50 | p99 | max | anchor | ratio p50 / anchor |")
P("|---|---|---|---|---|---|---|---|")
for key, label in (("default", "swiftlet, Fast DDS default transports (SHM / data sharing)"),
                   ("udpv4", "swiftlet, Fast DDS UDPv4 loopback only (bench/qos_udp.xml)")):
    h = hops[key]
    if not h:
        P(f"| {label} | failed | | | | | | |")
        continue
    r = h["p50_us"] / cy_oneway if cy_oneway else None
    h["ratio_p50_over_cyclone_oneway"] = r
    P(f"| {label} | {h['samples']} | {h['lost']} | {fmt(h['p50_us'])} | {fmt(h['p99_us'])} | {fmt(h['max_us'])} | "
      f"Cyclone one-way p50 {fmt(cy_oneway)} | {fmt(r, 2)}x |")
if cy:
    P(f"| Cyclone DDS ddsperf ping/pong, 168 B, 512 Hz, round trip / 2 | {cy['roundtrips']} | | "
      f"{fmt(cy['rtt_p50_us'] / 2)} | {fmt(cy['rtt_p99_us'] / 2)} | {fmt(cy['rtt_max_us'] / 2)} | (anchor) | 1.00x |")
    P("")
    P(f"ddsperf reports per-second percentiles: p50 is the median of {cy['intervals']} per-second round-trip p50s, "
      "p99 and max the largest per-second values; all halved for one way.")
else:
    P("| Cyclone DDS ddsperf | not run (install cyclonedds-tools) | | | | | | |")
if hops["default"] and cy_oneway:
    aims.append(("DDS hop p50 no slower than Cyclone one-way", f"{fmt(hops['default']['ratio_p50_over_cyclone_oneway'], 2)}x",
                 hops["default"]["ratio_p50_over_cyclone_oneway"] <= 1.0))
hf, cyf = load("hop_default_fifo.json"), ddsperf(os.path.join(work, "ddsperf_ping_fifo.txt"))
if hf:
    hops["default_fifo"], hops["cyclone_ddsperf_fifo"] = hf, cyf
    cyf_oneway = cyf["rtt_p50_us"] / 2 if cyf else None
    rf = hf["p50_us"] / cyf_oneway if cyf_oneway else None
    hf["ratio_p50_over_cyclone_oneway"] = rf
    P("")
    P("Both sides again under SCHED_FIFO (`chrt -f`), swiftlet's hop and its anchor alike:")
    P("")
    P("| path | samples | lost | p50 | p99 | max | anchor | ratio p50 / anchor |")
    P("|---|---|---|---|---|---|---|---|")
    P(f"| swiftlet, default transports, SCHED_FIFO | {hf['samples']} | {hf['lost']} | {fmt(hf['p50_us'])} | "
      f"{fmt(hf['p99_us'])} | {fmt(hf['max_us'])} | Cyclone one-way p50 {fmt(cyf_oneway)} | {fmt(rf, 2)}x |")
    if cyf:
        P(f"| Cyclone DDS ddsperf ping/pong, SCHED_FIFO, round trip / 2 | {cyf['roundtrips']} | | "
          f"{fmt(cyf['rtt_p50_us'] / 2)} | {fmt(cyf['rtt_p99_us'] / 2)} | {fmt(cyf['rtt_max_us'] / 2)} | (anchor) | 1.00x |")
        aims.append(("DDS hop p50 no slower than Cyclone one-way, both SCHED_FIFO", f"{fmt(rf, 2)}x", rf <= 1.0))


# 3/4. Launches ---------------------------------------------------------------------------------
def procs_table(procs):
    P("| process | CPU % (user + sys) | user % | sys % | RSS MB (peak) | threads | ctx switches vol / invol |")
    P("|---|---|---|---|---|---|---|")
    for p in procs or []:
        P(f"| {p['name']} | {fmt(p['cpu_pct'])} | {fmt(p['user_pct'])} | {fmt(p['sys_pct'])} | "
          f"{fmt(p['rss_mb'])} ({fmt(p['peak_rss_mb'])}) | {p['threads']} | {p['vcsw']} / {p['ivcsw']} |")
    if procs:
        tot = sum(p["cpu_pct"] for p in procs)
        P(f"| **all** | {fmt(tot)} of {os.cpu_count() * 100} | {fmt(sum(p['user_pct'] for p in procs))} | "
          f"{fmt(sum(p['sys_pct'] for p in procs))} | {fmt(sum(p['rss_mb'] for p in procs))} | | |")


def run_info(prefix):
    m = load(f"{prefix}/metrics.json", {})
    try:
        rc = int(open(os.path.join(work, f"{prefix}.rc")).read().strip())
    except (OSError, ValueError):
        rc = None
    return m, rc, load(f"{prefix}_procs.json", []), load(f"{prefix}_probe.json", {})


def discovered_s(prefix):
    """Start-up to all-discovered, s: the launcher's "discovered" event (every component's Health
    seen, counted from its first start), None when the run has none."""
    try:
        db = sqlite3.connect(f"file:{os.path.join(work, prefix, 'recording.sqlite')}?mode=ro", uri=True)
        row = db.execute("select detail from events where kind = 'discovered'").fetchone()
    except sqlite3.Error:
        return None
    m = re.search(r"([0-9.]+) s after", row[0]) if row else None
    return float(m.group(1)) if m else None


MODES = (("rt", "periodic"), ("rt_event", "event"), ("rt_no_data_sharing", "periodic, data sharing off"),
         ("rt_secured", "periodic, secured"), ("rt_fifo", "periodic, SCHED_FIFO"),
         ("rt_event_fifo", "event, SCHED_FIFO"), ("rt_event_fifo_pinned", "event, SCHED_FIFO, one CPU"),
         ("rt_event_chain", "event, SCHED_FIFO chain"), ("rt_event_chain_pinned", "event, SCHED_FIFO chain, one CPU"))
runs = {mode: run_info(prefix) for prefix, mode in MODES if os.path.exists(os.path.join(work, f"{prefix}.rc"))}


def loop_rows(probe):
    """(process, loop dict, Health report count, last report stamp) for every loop of the run."""
    for name, h in sorted((probe.get("health") or {}).items()):
        for lp in h.get("loops", []):
            yield name, lp, h


def median_window(lp):
    """The loop's typical p99 period error: the median over its Health windows (about 0.5 s each)."""
    return lp.get("window_p99_median_us", lp["period_error_p99_us"])


def is_512(lp):
    return abs(lp["target_hz"] - 512.0) < 0.5


def worst_periodic_error(probe, pick=is_512):
    """The largest p99 period error among the run's periodic loops that pick() selects (the aim's
    512 Hz loops by default: plant, and guidance and attitude where they are periodic), us."""
    errs = [median_window(lp) for _, lp, _ in loop_rows(probe) if pick(lp)]
    return max(errs) if errs else None


res["end_to_end"] = {"scenario": rt_scenario, "modes": {}}
outcomes = ", ".join(f"{mode}: outcome {r[0].get('outcome', 'n/a')}, launcher exit {r[1]}" for mode, r in runs.items())
P("")
P(f"## 3. End to end, real time: `{rt_scenario}` ({outcomes})")
P("")
P("The same scenario up to nine times in this run: **periodic** (each process polls its newest inputs at its own "
  "rate), **event** (`--set estimator.trigger=event --set guidance.trigger=event --set attitude.trigger=event`: the "
  "estimator runs on each IMU or mocap sample and publishes for both, guidance on each estimate, attitude on each "
  "estimate and each setpoint, each run inline on the DDS listener thread that delivered the sample), periodic "
  "with **data sharing off** (as under security, without it) and **secured** by DDS-Security (`--secure`, every "
  "process with its own identity), and the first two again "
  "with `--rt-priority 50` (**SCHED_FIFO**: every component but the recorder; only where the machine allows it), "
  "and event-driven under SCHED_FIFO once more with `--cpus <last CPU>` (**one CPU**: every component but the "
  "recorder on that CPU, the recorder free to use the others), and event-driven twice more, on both CPUs and on one, "
  "with `--rt-priority 50 --rt-chain` (**SCHED_FIFO chain**: plant and mocap at 50, estimator 51, guidance 52, "
  "attitude 53, so that each stage preempts the ones upstream of it). Mocap and plant are periodic in all. The aim "
  "figure is the software latency, from the write of a mocap sample by the mocap process to the write of the first "
  "motor command that used it, both taken from the DDS source times in the recording; the rows above it add the "
  "simulated Optitrack link (latency 10 ms + up to 2 ms jitter) and the 120 Hz sample age.")
P("")
P("| figure | mode | p50 | p99 | max | samples | anchor (event-driven aim) | ratio p50 / aim, p99 / aim |")
P("|---|---|---|---|---|---|---|---|")
for mode, (m, rc, procs, probe) in runs.items():
    e2e = m.get("e2e_latency_us", {})
    pe = probe.get("e2e", {})
    res["end_to_end"]["modes"][mode] = {"launcher_rc": rc, "outcome": m.get("outcome"), "e2e_latency_us": e2e,
                                        "recording_e2e": pe, "topics": m.get("topics"), "processes": procs,
                                        "health": probe.get("health"),
                                        "worst_512hz_loop_error_p99_us": worst_periodic_error(probe),
                                        "worst_1khz_loop_error_p99_us": worst_periodic_error(
                                            probe, lambda lp: lp["target_hz"] >= 900)}
    if e2e:
        P(f"| mocap sample -> motor command that used it (us) | {mode} | {fmt(e2e.get('p50'))} | {fmt(e2e.get('p99'))} | "
          f"{fmt(e2e.get('max'))} | {pe.get('age_us', {}).get('count', '')} | p50 150, p99 500 | "
          f"{fmt(e2e.get('p50', float('nan')) / 150, 2)}x, {fmt(e2e.get('p99', float('nan')) / 500, 2)}x |")
    for key, label in (("first_use_us", "same, first motor command per mocap sample (recording)"),
                       ("software_us", "software only: recorder got mocap sample -> recorder got that first motor command"),
                       ("written_us", "**software: mocap/pose written -> first motor command using it written** (aim figure)")):
        v = pe.get(key, {})
        if v.get("count"):
            P(f"| {label} | {mode} | {fmt(v.get('p50'))} | {fmt(v.get('p99'))} | {fmt(v.get('max'))} | {v['count']} | "
              f"p50 150, p99 500 | {fmt(v['p50'] / 150, 2)}x, {fmt(v['p99'] / 500, 2)}x |")
    for key, label in (("mocap_to_estimate", "stage: mocap/pose written -> first estimate from it written"),
                       ("estimate_to_setpoint", "stage: that estimate -> first setpoint from it written"),
                       ("setpoint_to_command", "stage: that setpoint -> first motor command after it with its origin written")):
        v = pe.get("stages_us", {}).get(key, {})
        if v.get("count"):
            P(f"| {label} | {mode} | {fmt(v.get('p50'))} | {fmt(v.get('p99'))} | {fmt(v.get('max'))} | {v['count']} | | |")
    w = worst_periodic_error(probe)
    P(f"| p99 period error of the periodic 512 Hz loops, median window, worst loop (us) | {mode} | | {fmt(w)} | | | aim < 200 | "
      f"{fmt(w / 200 if w is not None else None, 2)}x |")
for mode, (m, rc, procs, probe) in runs.items():
    for t in ("sensors/imu", "mocap/pose", "estimator/state", "guidance/attitude_setpoint", "attitude/motor_command"):
        tm = (m.get("topics") or {}).get(t)
        if tm and isinstance(tm.get("latency_us"), dict):
            lu = tm["latency_us"]
            P(f"| hop `{t}` publish -> recorder (us) at {fmt(tm.get('rate_hz'))} Hz | {mode} | {fmt(lu.get('p50'))} | "
              f"{fmt(lu.get('p99'))} | {fmt(lu.get('max'))} | | | |")
for mode in ("event", "event, SCHED_FIFO", "event, SCHED_FIFO, one CPU", "event, SCHED_FIFO chain",
             "event, SCHED_FIFO chain, one CPU"):
    if mode not in runs:
        continue
    full = runs[mode][0].get("e2e_latency_us", {})
    sw = runs[mode][3].get("e2e", {}).get("written_us", {})
    if sw.get("count"):
        tail = f" (with the simulated link and sample age: {fmt(full.get('p50'))} / {fmt(full.get('p99'))})"
        aims.append((f"e2e p50 <= 150 us ({mode})", f"{fmt(sw['p50'])} us{tail}", sw["p50"] <= 150))
        aims.append((f"e2e p99 <= 500 us ({mode})", f"{fmt(sw['p99'])} us", sw["p99"] <= 500))
P("")
P("Loops, from the `Health` reports in the recording. Each report carries the p99 period error of the window "
  "since the one before (about 0.5 s); the table shows the median window (the run's typical p99, which the aim "
  "is judged on), the worst window and the last one. Target `event`: a triggered loop, which runs on input "
  "arrival and at its configured rate without input; it has no nominal period, so no period error.")
P("")
P("| mode | process | loop | target Hz | achieved Hz | achieved / target | p99 period error us: median window | worst window | last window | anchor (aim < 200 us, median) | Health reports recorded, last at t s |")
P("|---|---|---|---|---|---|---|---|---|---|---|")
loop_ok = {}
for mode, (m, rc, procs, probe) in runs.items():
    loop_ok[mode] = True
    t0_ns = (probe.get("truth") or {}).get("first_stamp_ns", 0)
    for name, lp, h in loop_rows(probe):
        tgt, ach, err = lp["target_hz"], lp["achieved_hz"], median_window(lp)
        last = f"{h.get('reports')}, {fmt((h.get('stamp_ns', 0) - t0_ns) * 1e-9, 1)}"
        if tgt:
            P(f"| {mode} | {name} | {lp['name']} | {fmt(tgt)} | {fmt(ach)} | {fmt(ach / tgt, 3)} | {fmt(err)} | "
              f"{fmt(lp.get('window_p99_worst_us'))} | {fmt(lp['period_error_p99_us'])} | {fmt(err / 200.0, 2)}x | {last} |")
        else:
            P(f"| {mode} | {name} | {lp['name']} | event | {fmt(ach)} | | n/a | | | | {last} |")
        if is_512(lp) and (err >= 200 or abs(ach - tgt) > 0.02 * tgt):
            loop_ok[mode] = False
for mode, ok in loop_ok.items():
    w = worst_periodic_error(runs[mode][3])
    k = worst_periodic_error(runs[mode][3], lambda lp: lp["target_hz"] >= 900)
    tail = max((lp.get("window_p99_worst_us", 0) for _, lp, _ in loop_rows(runs[mode][3]) if is_512(lp)), default=None)
    aims.append((f"512 Hz loops with p99 period error < 200 us ({mode})",
                 f"median window {fmt(w)} us, worst window {fmt(tail)} us (1 kHz mocap and estimator loops: {fmt(k)} us)", ok))

# What DDS-Security costs: the periodic run against the same run secured, side by side.
if "periodic" in runs and "periodic, secured" in runs:
    prefix_of = {mode: prefix for prefix, mode in MODES}
    e2e = lambda mode: runs[mode][0].get("e2e_latency_us") or {}
    written = lambda mode: runs[mode][3].get("e2e", {}).get("written_us") or {}
    COST = (("e2e_p50_us", "mocap sample -> motor command p50 (us)", lambda mode: e2e(mode).get("p50")),
            ("e2e_p99_us", "mocap sample -> motor command p99 (us)", lambda mode: e2e(mode).get("p99")),
            ("written_p50_us", "software: mocap/pose written -> motor command written p50 (us)",
             lambda mode: written(mode).get("p50")),
            ("written_p99_us", "software: same, p99 (us)", lambda mode: written(mode).get("p99")),
            ("loop_error_p99_us", "p99 period error of the 512 Hz loops, median window, worst loop (us)",
             lambda mode: worst_periodic_error(runs[mode][3])),
            ("discovered_s", "start-up to all-discovered (s)", lambda mode: discovered_s(prefix_of[mode])),
            ("cpu_pct", "CPU of every process (% of one CPU)",
             lambda mode: sum(p["cpu_pct"] for p in runs[mode][2]) if runs[mode][2] else None))
    retried = os.path.exists(os.path.join(work, "rt_secured.retried"))
    P("")
    P("Security's cost (`--secure`, a keystore from `swiftlet keys create`: PKI-DH authentication, "
      "access control, AES-GCM encryption of every topic, data sharing off) against the periodic run "
      "of this table, the anchor, and the periodic run with data sharing off and no security "
      "(`SWIFTLET_QOS_FILE` from `bench/qos_no_data_sharing.py`): the part of the cost that is data "
      "sharing's" + (" (the first secured launch aborted before it flew, a lost "
      "handshake of Fast DDS 2.9, docs/security.md; the row is the second)" if retried else "") + ":")
    P("")
    no_ds = "periodic, data sharing off" in runs
    ratio = lambda b, a: fmt(b / a, 2) + "x" if a and b else "n/a"
    if no_ds:
        P("| figure | periodic | data sharing off | secured | data sharing off / periodic | secured / periodic |")
        P("|---|---|---|---|---|---|")
    else:
        P("| figure | periodic | secured | secured / periodic |")
        P("|---|---|---|---|")
    cost = {"retried": retried}
    for key, label, get in COST:
        a, b = get("periodic"), get("periodic, secured")
        cost[key] = {"unsecured": a, "secured": b}
        if no_ds:
            d = cost[key]["data_sharing_off"] = get("periodic, data sharing off")
            P(f"| {label} | {fmt(a)} | {fmt(d)} | {fmt(b)} | {ratio(d, a)} | {ratio(b, a)} |")
        else:
            P(f"| {label} | {fmt(a)} | {fmt(b)} | {ratio(b, a)} |")
    res["end_to_end"]["security_cost"] = cost
for mode, (m, rc, procs, probe) in runs.items():
    P("")
    P(f"Processes, {mode} (sampled from /proc every 0.25 s while the run lasted):")
    P("")
    procs_table(procs)

def steady_rtf(prefix):
    m = run_info(prefix)[0]
    sim, wall = m.get("stepping_sim_s"), m.get("stepping_wall_s")
    return sim / wall if sim and wall else None


# The composed and the --inproc runs: the one with the median steady real-time factor is shown,
# all are listed.
def repeated(base):
    runs = sorted((p for p in (f"{base}{k}" for k in (1, 2, 3)) if os.path.exists(os.path.join(work, f"{p}.rc"))),
                  key=lambda p: steady_rtf(p) or 0.0)
    return runs, [steady_rtf(p) for p in sorted(runs)]


board, board_rtfs = repeated("ls_board")
dds, dds_rtfs = repeated("ls_dds")
composed, composed_rtfs = repeated("ls_compose")
inproc, inproc_rtfs = repeated("ls_inproc")
REPEATED = {"ls_board": board_rtfs, "ls_dds": dds_rtfs, "ls_compose": composed_rtfs, "ls_inproc": inproc_rtfs}
LOCKSTEP = []
if board:
    LOCKSTEP.append((board[len(board) // 2], "processes, the clock by the tick board"))
if dds:
    LOCKSTEP.append((dds[len(dds) // 2], "processes, the clock by DDS (before the board)"))
if composed:
    LOCKSTEP.append((composed[len(composed) // 2], "composed in one process (--compose)"))
if inproc:
    LOCKSTEP.append((inproc[len(inproc) // 2], "in one thread without DDS (--inproc)"))
AIM = {"ls_inproc": 200, "ls_compose": 20, "ls_board": 5, "ls_dds": 5}  # x real time
res["lockstep"] = {}
for prefix, deployment in LOCKSTEP:
    if not os.path.exists(os.path.join(work, f"{prefix}.rc")):
        continue
    m, rc, procs, probe = run_info(prefix)
    sim_t, wall_t = m.get("sim_time_s"), m.get("wall_time_s")
    rtf = sim_t / wall_t if sim_t and wall_t else None
    st_sim, st_wall = m.get("stepping_sim_s"), m.get("stepping_wall_s")
    steady = st_sim / st_wall if st_sim and st_wall else None
    truth = probe.get("truth", {})
    aim = next(a for base, a in AIM.items() if prefix.startswith(base))
    res["lockstep"][prefix] = {"scenario": ls_scenario, "deployment": deployment, "launcher_rc": rc,
                               "outcome": m.get("outcome"), "sim_time_s": sim_t, "wall_time_s": wall_t, "rtf": rtf,
                               "stepping_sim_s": st_sim, "stepping_wall_s": st_wall, "steady_rtf": steady,
                               "truth": truth, "processes": procs, "health": probe.get("health")}
    P("")
    P(f"## 4. Lockstep real-time factor, {deployment}: `{ls_scenario}` (outcome {m.get('outcome', 'n/a')}, "
      f"launcher exit {rc})")
    P("")
    P("| figure | value | anchor | ratio |")
    P("|---|---|---|---|")
    if rtf:
        P(f"| sim_time_s / wall_time_s (metrics.json; wall includes start-up, discovery, shutdown) | "
          f"{fmt(sim_t, 2)} s / {fmt(wall_t, 2)} s | 1.0 (real time); aim {aim}x | {fmt(rtf, 2)}x; {fmt(rtf / aim, 2)} of aim |")
    if steady:
        P(f"| steady state: stepping_sim_s / stepping_wall_s (metrics.json: the launcher's first step to its last) | "
          f"{fmt(st_sim, 2)} s / {fmt(st_wall, 2)} s | 1.0; aim {aim}x | {fmt(steady, 2)}x; {fmt(steady / aim, 2)} of aim |")
    for base, rtfs in REPEATED.items():
        if prefix.startswith(base) and len(rtfs) > 1:
            P(f"| steady state of each run, in order (this table: the median) | "
              f"{', '.join(fmt(r, 2) + 'x' for r in rtfs)} | | |")
            res["lockstep"][prefix]["steady_rtf_of_each_run"] = rtfs
    if prefix.startswith("ls_board") and dds and steady and steady_rtf(dds[len(dds) // 2]):
        before = steady_rtf(dds[len(dds) // 2])
        P(f"| against the clock by DDS in this run (median steady, next table) | {fmt(steady, 2)}x / {fmt(before, 2)}x "
          f"| the DDS clock | {fmt(steady / before, 2)}x faster |")
        res["lockstep"][prefix]["ratio_to_dds_clock"] = steady / before
    if truth.get("count") and steady:
        P(f"| sim/truth samples recorded | {truth['count']} over "
          f"{fmt((truth['last_stamp_ns'] - truth['first_stamp_ns']) * 1e-9, 2)} s sim | | "
          f"{fmt(st_wall / (st_sim * 512) * 1e6)} us wall per 1/512 s of sim (steady) |")
    best = steady or rtf
    if best and not prefix.startswith("ls_dds"):  # the DDS clock is the before, not an aim
        aims.append((f"lockstep >= {aim}x real time ({deployment})", f"{fmt(best, 2)}x (steady)", best >= aim))
    P("")
    P(f"Processes during the lockstep run, {deployment}:")
    P("")
    procs_table(procs)

P("")
P("## Aims")
P("")
P("| aim | measured | |")
P("|---|---|---|")
for a, v, ok in aims:
    P(f"| {a} | {v} | {'met' if ok else 'missed'} |")
res["aims"] = [{"aim": a, "measured": v, "met": bool(ok)} for a, v, ok in aims]
mc = res["machine"]
P("")
P(f"Machine: {mc['nproc']} CPUs, {mc['cpu']}, Linux {mc['kernel']}; load average at the end "
  f"{', '.join(f'{x:.2f}' for x in mc['load_avg_at_end'])}. Date {res['time']}. Command: `{command}`.")
table = "\n".join(lines)
res["table_markdown"] = table
print(table)
os.makedirs(os.path.dirname(out_path), exist_ok=True)
with open(out_path, "w") as f:
    json.dump(res, f, indent=2)
print(f"\n(written {out_path})", file=sys.stderr)
