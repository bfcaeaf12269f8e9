#!/usr/bin/env bash
# The control run of scenario.geofence-hold: the same flight with guidance's in-flight geofence
# off must leave the arena (outcome crashed), so that the hold the scenario expects is the
# fence's doing and not the flightplan's.
# usage: geofence_unenforced.sh SWIFTLET_CLI SCENARIO OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; scenario="$2"; out="$3"; domain="$4"
rm -rf "$out"
"$cli" launch "$scenario" --quiet --no-report --domain "$domain" --out "$out" --set guidance.geofence.enforce=false \
  > "$out.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || { echo "geofence off: the launch passed its expectations"; exit 1; }
grep -q '"outcome": "crashed"' "$out/metrics.json" || { echo "geofence off: not crashed"; cat "$out.log"; exit 1; }
grep -q '"geofence_holds": \[\]' "$out/metrics.json" || { echo "geofence off: a hold was reported"; exit 1; }
echo "geofence off: $(grep -o '"outcome_detail": "[^"]*"' "$out/metrics.json")"
