#!/usr/bin/env bash
# `swiftlet mission send` through its command line against a running real-time launch
# (tests/integration/mission_send.yaml): refusals by the check before sending (exit 2, the rule
# and the waypoint named), a refusal by guidance on board (exit 2, its rule; the plan flown
# stays), a plan with the id being flown, and an accepted plan that the vehicle then flies (the
# launch's expect: block checks where it ended).
# usage: mission_send.sh SWIFTLET_CLI SCENARIO OUT_DIR DOMAIN
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/checks.sh"
cli="$1"; scenario="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
plan() {  # name, id, second waypoint's map body: a take-off hover, then that waypoint
  printf 'id: %s\nwaypoints:\n  - {p_W: [0, 0, -1], acceptance_radius_m: 0.3}\n  - {%s}\n' "$2" "$3" > "$out/$1.yaml"
}
plan below 31 "p_W: [1, 0, 5]"
plan far 32 "p_W: [1000000000, 0, -1]"
plan fast 33 "p_W: [2, 0, -1], speed_mps: 25"
plan beyond_arena 34 "p_W: [10, 0, -1]"
plan same_id 1 "p_W: [1, 0, -1]"
plan good 35 "p_W: [-1.5, 1, -1.2], acceptance_radius_m: 0.15"
printf 'id: 36\nwaypoints: []\n' > "$out/empty.yaml"
printf 'id: 37\nwaypoints:\n  - {p_W: [.nan, 0, -1]}\n' > "$out/nan.yaml"

send() {  # expected exit code, text the output must hold, file, options...
  local rc_wanted="$1" text="$2" file="$3"; shift 3
  "$cli" mission send "$out/$file.yaml" --domain "$domain" --timeout 30 "$@" > "$out/$file.out" 2>&1; local rc=$?
  if [ "$rc" -ne "$rc_wanted" ]; then echo "mission send $file: exit $rc, expected $rc_wanted: $(cat "$out/$file.out")"; return 1; fi
  grep -qF -- "$text" "$out/$file.out" || { echo "mission send $file: no '$text' in: $(cat "$out/$file.out")"; return 1; }
}

"$cli" launch "$scenario" --quiet --domain "$domain" --out "$out/run" > "$out/launch.log" 2>&1 &
launch=$!
# Refused before anything is sent: no vehicle needed for these.
check "below ground" send 2 "below-ground at waypoint 1" below
check "10^9 m away" send 2 "outside-geofence at waypoint 1" far
check "too fast" send 2 "too-fast at waypoint 1: speed_mps 25" fast
check "empty" send 2 "empty: the flightplan has no waypoints" empty
check "NaN" send 2 "not-finite at waypoint 0" nan
# Inside a default guidance's fence (50 m), outside this scenario's arena: refused here when the
# scenario is named, and by guidance on board (the plan flown stays) when it is not.
check "beyond the scenario's arena, checked here" send 2 "refused by the check against component 'guidance' of" beyond_arena --scenario "$scenario"
check "beyond the arena, refused on board" send 2 "refused by 'guidance': outside-geofence at waypoint 1" beyond_arena
check "the id being flown" send 2 "flies flightplan 1 already" same_id
check "accepted" send 0 "'guidance' flies flightplan 35" good
wait $launch; rc=$?
check "the launch completed with the sent plan flown (expect: block)" test "$rc" -eq 0
[ "$rc" -eq 0 ] || tail -20 "$out/launch.log"
check "metrics.json names the refusal" grep -q '"refusal": "outside-geofence at waypoint 1' "$out/run/metrics.json"
finish "mission send test"
