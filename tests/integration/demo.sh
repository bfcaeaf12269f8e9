#!/usr/bin/env bash
# `swiftlet demo`'s comparison (the default demo: a scenario in real time with bang-bang, then
# with PID, and their comparison) on a short scenario, forward rest to rest, through the command
# line: both flights complete, each has its report, and the comparison names both controllers
# with a time for each.
# usage: demo.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
source "$(dirname "$0")/checks.sh"

"$cli" demo --scenario "$src/deploy/scenarios/forward.yaml" --domain "$domain" --out "$out/demo" >"$out/demo.log" 2>&1
rc=$?
check "demo: exit 0 (got $rc; $out/demo.log)" test "$rc" -eq 0
for c in bangbang pid; do
  check "demo: $c flew in real time and completed" grep -q '"outcome": "completed"' "$out/demo/$c/metrics.json"
  check "demo: $c has a report" test -s "$out/demo/$c/report.html"
  check "demo: the log says it flew $c" grep -q "demo: flying .*forward.yaml in real time with $c" "$out/demo.log"
  # A row of the comparison per controller, with a figure in every manoeuvre's cell.
  check "demo: the comparison has a $c row with figures" grep -qE "^\| $c \| [0-9]" "$out/demo.log"
done
check "demo: compare.html written" test -s "$out/demo/compare.html"
check "demo: compare.html names both runs" bash -c "grep -q bangbang '$out/demo/compare.html' && grep -q pid '$out/demo/compare.html'"
finish demo
