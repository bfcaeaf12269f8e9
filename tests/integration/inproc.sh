#!/usr/bin/env bash
# launch --inproc (one thread, no DDS) on the rectangle:
# - it completes with the scenario's expectations, says in metrics.json and the report that no
#   DDS was involved, and `report`, `compare` and `export` read its run directory;
# - two runs export byte-identical CSVs and write the same metrics.json but for wall times;
# - it agrees with the composed lockstep run of the same scenario and seed within the tolerances
#   of inproc_agreement.py;
# - sweep --inproc writes its table; faults that need processes, --realtime and --compose are
#   refused with exit code 2 and a message naming them.
# usage: inproc.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR DOMAIN (DOMAIN: the lockstep run's)
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
source "$(dirname "$0")/checks.sh"
rect="$src/deploy/scenarios/rectangle.yaml"
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }

for r in a b; do
  "$cli" launch "$rect" --inproc --quiet --out "$out/$r" >"$out/$r.log" 2>&1
  rc=$?
  check "inproc $r: exit 0 (got $rc; $out/$r.log)" test "$rc" -eq 0
done
check "metrics: transport inproc" test "$(field "$out/a/metrics.json" '["transport"]')" = inproc
check "metrics: deployment inproc" test "$(field "$out/a/metrics.json" '["deployment"]')" = inproc
check "metrics: three laps" test "$(field "$out/a/metrics.json" '["laps"].__len__()')" -ge 3
check "report: says no DDS" grep -q "No DDS was involved" "$out/a/report.html"
for r in a b; do "$cli" export "$out/$r" --csv "$out/$r/csv" >>"$out/$r.log" 2>&1; done
check "export: every topic" test "$(ls "$out/a/csv" | wc -l)" -ge 8
check "determinism: byte-identical CSVs" diff -r "$out/a/csv" "$out/b/csv"
strip() { python3 -c "import json,sys; m=json.load(open(sys.argv[1])); [m.pop(k) for k in ('wall_time_s','stepping_wall_s')]; print(json.dumps(m, sort_keys=True))" "$1"; }
check "determinism: metrics.json equal but for wall times" test "$(strip "$out/a/metrics.json")" = "$(strip "$out/b/metrics.json")"
cp "$out/a/metrics.json" "$out/a-metrics.json"
"$cli" report "$out/a" >"$out/report.log" 2>&1
check "report DIR: metrics.json rebuilt as written" cmp "$out/a-metrics.json" "$out/a/metrics.json"

"$cli" launch "$rect" --lockstep --compose --quiet --no-report --domain "$domain" --out "$out/lockstep" >"$out/lockstep.log" 2>&1
rc=$?
check "lockstep: exit 0 (got $rc; $out/lockstep.log)" test "$rc" -eq 0
"$cli" export "$out/lockstep" --csv "$out/lockstep/csv" >>"$out/lockstep.log" 2>&1
python3 "$src/tests/integration/inproc_agreement.py" "$out/lockstep" "$out/a" >"$out/agreement.txt" 2>&1
rc=$?
cat "$out/agreement.txt"
check "agreement with lockstep (see above)" test "$rc" -eq 0
"$cli" compare "$out/lockstep" "$out/a" >"$out/compare.log" 2>&1
rc=$?
check "compare: lockstep against inproc, exit 0 (got $rc; $out/compare.log)" test "$rc" -eq 0
check "compare: a table" grep -q "^|" "$out/compare.log"

"$cli" sweep "$src/deploy/scenarios/forward.yaml" --param guidance.guidance.model.drag_scale=1,2 --inproc --jobs 2 \
  --out "$out/sweep" --metric "legs[-1].time_of_arrival_s" >"$out/sweep.log" 2>&1
rc=$?
check "sweep --inproc: exit 0 (got $rc; $out/sweep.log)" test "$rc" -eq 0
check "sweep --inproc: a header and two rows with arrivals" test "$(grep -c -E '^(1|2),[a-z-]*,1,1,[0-9.]+$' "$out/sweep/sweep.csv")" -eq 2
check "sweep --inproc: runs were inproc" test "$(field "$out/sweep/run-1/metrics.json" '["transport"]')" = inproc

# set faults on the mocap work in process: the mocap degrades at 6 s and 9 s, and the run completes.
"$cli" launch "$src/deploy/scenarios/rectangle-mocap-degrades.yaml" --inproc --quiet --no-report --out "$out/degrades" \
  >"$out/degrades.log" 2>&1
rc=$?
"$cli" export "$out/degrades" --csv "$out/degrades/csv" >>"$out/degrades.log" 2>&1
check "mocap set faults: exit 0 (got $rc; $out/degrades.log)" test "$rc" -eq 0
check "mocap set faults: mocap/pose at 10 Hz after 6 s" python3 -c "
import csv, sys
rows = [int(r['stamp_ns']) for r in csv.DictReader(open(sys.argv[1]))]
t0 = rows[0]
late = [t for t in rows if 7e9 <= t - t0 <= 8.9e9]
sys.exit(0 if 15 <= len(late) <= 23 else 1)" "$out/degrades/csv/mocap_pose.csv"
refused() {  # what, expected message (grep -E), launch arguments...
  local what="$1" msg="$2"; shift 2
  "$cli" launch "$@" --inproc --quiet --out "$out/refused" >"$out/refused.log" 2>&1
  local rc=$?
  check "refused $what: exit 2 (got $rc)" test "$rc" -eq 2
  check "refused $what: message '$msg' ($(head -c 300 "$out/refused.log"))" grep -q -E -e "$msg" "$out/refused.log"
}
refused "kill fault" "the kill fault at 2\.5.* on 'guidance' starts or ends a process" "$src/deploy/scenarios/failover.yaml"
refused "hot standby" "a second guidance \(beside 'guidance'\)" "$src/deploy/scenarios/hot-standby.yaml" --lockstep
refused "--realtime" "drop --realtime" "$rect" --realtime
refused "--compose" "--inproc and --compose" "$rect" --compose
sed 's/^expect:/faults:\n  - {at_s: 1.0, stop: mocap}\nexpect:/' "$rect" >"$out/stop-fault.yaml"
refused "stop fault" "the stop fault at 1\.0.* on 'mocap'" "$out/stop-fault.yaml"
sed 's/^expect:/faults:\n  - {at_s: 1.0, set: "guidance.state_timeout_s=0.2"}\nexpect:/' "$rect" >"$out/set-fault.yaml"
refused "set fault on guidance" "only the mocap applies parameters in flight" "$out/set-fault.yaml"

finish inproc
