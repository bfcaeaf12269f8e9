#!/usr/bin/env bash
# Verbs through their command line, on composed lockstep runs (no timing involved):
# - `sweep` over 2 values x 2 controllers writes its table, CSV and plot with one row each;
# - `report DIR` rebuilds, from the recording alone, the metrics.json the launch wrote.
# usage: verbs.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
source "$(dirname "$0")/checks.sh"

# sweep: 2 x 2
"$cli" sweep "$src/deploy/scenarios/forward.yaml" --param guidance.guidance.model.drag_scale=1,2 \
  --controller bangbang --controller pid --compose --jobs 1 --domain "$domain" --out "$out/sweep" \
  --metric "legs[-1].time_of_arrival_s" >"$out/sweep.log" 2>&1
rc=$?
check "sweep: exit 0 (got $rc; $out/sweep.log)" test "$rc" -eq 0
rows() { grep -c -E "$1" "$2" 2>/dev/null || true; }
check "sweep.md: one row per value and controller" test "$(rows '^\| (1|2) \| (bangbang|pid) \| 1 \| 1 \| [0-9.]+ \|$' "$out/sweep/sweep.md")" -eq 4
check "sweep.csv: a header and four rows" test "$(wc -l <"$out/sweep/sweep.csv")" -eq 5
check "sweep.csv: every row has an arrival" test "$(rows '^(1|2),(bangbang|pid),1,1,[0-9.]+$' "$out/sweep/sweep.csv")" -eq 4
check "sweep.png: a PNG" bash -c "head -c 8 '$out/sweep/sweep.png' | od -An -c | grep -q 'P   N   G'"
check "sweep: four run directories" test "$(ls -d "$out"/sweep/run-*/ 2>/dev/null | wc -l)" -eq 4
check "sweep: no plot error" bash -c "! grep -q 'no plot' '$out/sweep.log'"

# report DIR: the metrics.json the launch wrote, rebuilt from recording.sqlite.
run="$out/sweep/run-0"
cp "$run/metrics.json" "$out/launch-metrics.json"
rm -f "$run/metrics.json" "$run/report.html"
"$cli" report "$run" >"$out/report.log" 2>&1
rc=$?
check "report: exit 0 (got $rc; $out/report.log)" test "$rc" -eq 0
check "report: metrics.json rebuilt" test -s "$run/metrics.json"
check "report: report.html rebuilt" test -s "$run/report.html"
check "report: metrics.json byte-identical to the launch's" cmp "$out/launch-metrics.json" "$run/metrics.json"

finish verbs
