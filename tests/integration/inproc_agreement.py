#!/usr/bin/env python3
"""inproc_agreement.py LOCKSTEP_DIR INPROC_DIR: the metrics of an --inproc run against the lockstep run
of the same scenario and seed, within tolerances (tests/integration/inproc.sh says why they differ).
Each line says one comparison; exit 1 when one is outside its tolerance."""
import csv
import json
import math
import sys

# An --inproc tick uses every sample in the tick it was made; a lockstep run adds one plant tick
# (1.95 ms) per hop, about three from the IMU to the rotors. The loop is the same, so the flights
# differ by that delay's effect: milliseconds on arrival times, centimetres on distances.
TOL = {"lap_time_s": 0.05, "time_of_arrival_s": 0.05, "overshoot_m": 0.05, "velocity_error_mps": 0.10,
       "min_distance_m": 0.05, "max_speed_mps": 0.05, "rms_estimate_error_m": 0.01}


def max_speed(run):
    with open(f"{run}/csv/sim_truth.csv") as f:
        rows = list(csv.DictReader(f))
    return max(math.sqrt(sum(float(r[f"v_WB_W_{i}"]) ** 2 for i in range(3))) for r in rows)


def rms_estimate_error(run):
    """m, RMS distance of the estimate's position from the truth at the same stamp."""
    with open(f"{run}/csv/sim_truth.csv") as f:
        truth = {r["stamp_ns"]: [float(r[f"p_WB_{i}"]) for i in range(3)] for r in csv.DictReader(f)}
    errs = []
    with open(f"{run}/csv/estimator_state.csv") as f:
        for r in csv.DictReader(f):
            t = truth.get(r["stamp_ns"])
            if t:
                errs.append(sum((float(r[f"p_WB_{i}"]) - t[i]) ** 2 for i in range(3)))
    return math.sqrt(sum(errs) / len(errs))


def main(a, b):
    ma, mb = (json.load(open(f"{d}/metrics.json")) for d in (a, b))
    bad = 0

    def near(what, x, y, tol):
        nonlocal bad
        ok = x is not None and y is not None and abs(x - y) <= tol
        bad += not ok
        print(f"{'ok ' if ok else 'BAD'} {what}: lockstep {x} inproc {y} (tolerance {tol})")

    def same(what, x, y):
        nonlocal bad
        bad += x != y
        print(f"{'ok ' if x == y else 'BAD'} {what}: lockstep {x} inproc {y}")

    same("outcome", ma["outcome"], mb["outcome"])
    same("laps", len(ma["laps"]), len(mb["laps"]))
    same("legs", len(ma["legs"]), len(mb["legs"]))
    for i, (la, lb) in enumerate(zip(ma["laps"], mb["laps"])):
        near(f"laps[{i}].lap_time_s", la["lap_time_s"], lb["lap_time_s"], TOL["lap_time_s"])
        for w, (x, y) in enumerate(zip(la["min_distance_m"], lb["min_distance_m"])):
            near(f"laps[{i}].min_distance_m[{w}]", x, y, TOL["min_distance_m"])
    for i, (la, lb) in enumerate(zip(ma["legs"], mb["legs"])):
        for k in ("time_of_arrival_s", "overshoot_m", "velocity_error_mps", "min_distance_m"):
            near(f"legs[{i}].{k}", la[k], lb[k], TOL[k])
    near("max_speed_mps", max_speed(a), max_speed(b), TOL["max_speed_mps"])
    near("rms_estimate_error_m", rms_estimate_error(a), rms_estimate_error(b), TOL["rms_estimate_error_m"])
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
