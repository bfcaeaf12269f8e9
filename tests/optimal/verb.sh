#!/usr/bin/env bash
# `swiftlet optimal` from the command line: a rest-to-rest JSON, the exit codes of bad problems
# and bad options, and --suggest-speeds writing a flightplan the guidance loads.
set -euo pipefail
swiftlet="$1"; deploy="$2"; work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
vehicle="$deploy/vehicles/bebop.yaml"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$swiftlet" optimal --vehicle "$vehicle" --from 0,0,-1 --to 2.5,0,-1 --out "$work/r.json"
python3 - "$work/r.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "optimal" and j["exit_code"] == 0, j["status"]
assert 0.6 < j["min_time_s"] < 0.7, j["min_time_s"]
assert len(j["trajectory"]["t_s"]) == len(j["trajectory"]["x"]) == 81
PY

rc=0; "$swiftlet" optimal --vehicle "$vehicle" --from 0,0,-1 --to 30,0,-1 --exit-speed 40 >"$work/o" 2>"$work/e" || rc=$?
[ "$rc" -eq 2 ] || fail "unreachable exit speed: exit code $rc, want 2"
grep -q '"min_time_s":null' "$work/o" || fail "unreachable exit speed: min_time_s is not null"
grep -q 'unreachable' "$work/e" || fail "unreachable exit speed: no message: $(cat "$work/e")"

rc=0; "$swiftlet" optimal --vehicle "$vehicle" --from 0,0,-1 --to 2.5,0,-1 --set max_iterations=10 >"$work/o" 2>"$work/e" || rc=$?
[ "$rc" -eq 4 ] || fail "iteration limit: exit code $rc, want 4"
grep -q '"status":"not_converged"' "$work/o" || fail "iteration limit: status"

rc=0; "$swiftlet" optimal --vehicle "$vehicle" --from 0,0,-1 --to 2.5,0,-1 --set intervals_per_leg=2 2>"$work/e" >/dev/null || rc=$?
[ "$rc" -eq 2 ] || fail "bad setting: exit code $rc, want 2"
grep -q 'intervals_per_leg' "$work/e" || fail "bad setting: message does not name the key: $(cat "$work/e")"

rc=0; "$swiftlet" optimal --vehicle "$vehicle" --from 0,0 --to 2.5,0,-1 2>"$work/e" >/dev/null || rc=$?
[ "$rc" -eq 2 ] || fail "bad --from: exit code $rc, want 2"

"$swiftlet" optimal --vehicle "$vehicle" --max-tilt-deg 30 --suggest-speeds "$deploy/flightplans/rectangle.yaml" \
  --plan-out "$work/plan.yaml" --out "$work/s.json"
grep -q 'suggest-speeds' "$work/plan.yaml" || fail "suggested plan has no header"
"$swiftlet" optimal --vehicle "$vehicle" --max-tilt-deg 30 --flightplan "$work/plan.yaml" --out "$work/again.json" \
  || fail "the suggested flightplan does not load"
echo ok
