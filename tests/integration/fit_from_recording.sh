#!/usr/bin/env bash
# `swiftlet fit-transition RUN_DIR` on a launcher's run: fly long rest-to-rest legs in every
# direction (composed lockstep, PID handover off, as the generator flies them), fit the
# transition models from the recording, then fly forward with bangbang-comp on that fit: it
# must cut plain bang-bang's overshoot.
# usage: fit_from_recording.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
cat > "$out/legs.yaml" <<YAML
id: 21
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: forward, p_W: [6, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
  - {name: backward, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
  - {name: right, p_W: [0, 6, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
  - {name: left, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
  - {name: forward-4, p_W: [4, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
  - {name: backward-4, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
YAML
sed -e "s|^flightplan: .*|flightplan: $out/legs.yaml|" -e "s|^arena: .*|arena: {min: [-4, -4, -4], max: [10, 10, 0.5]}|" \
  -e "s|^timeout_s: .*|timeout_s: 40|" -e '/^expect:/,$d' "$src/deploy/scenarios/forward.yaml" > "$out/legs-scenario.yaml"
fly() {  # out name, scenario, controller, extra arguments
  local name="$1" scenario="$2" controller="$3"; shift 3
  "$cli" launch "$scenario" --lockstep --compose --quiet --no-report --controller "$controller" --domain "$domain" \
    --out "$out/$name" "$@" > "$out/$name.log" 2>&1 || { cat "$out/$name.log"; fail "$name: the flight failed"; }
}
fly legs "$out/legs-scenario.yaml" bangbang --set guidance.guidance.bangbang.pid_handover_radius_m=0

"$cli" fit-transition "$out/legs" -o "$out/fit.yaml" > "$out/fit.log" 2>&1 || { cat "$out/fit.log"; fail "fit-transition failed"; }
grep -qF "recording, 7 legs, 6 samples" "$out/fit.log" || { cat "$out/fit.log"; fail "not 6 samples from 7 legs"; }
for model in pitch_forward pitch_backward roll; do
  grep -q "^$model:" "$out/fit.yaml" || fail "no $model in the fit"
  [ "$(grep -c ": $model at " "$out/fit.log")" -eq 2 ] || { cat "$out/fit.log"; fail "$model: not 2 samples"; }
done
# A 60 deg rotation at up to 720 deg/s behind a 20 ms rotor lag: 0.08 s at the least; the
# generator's Bebop fit gives 0.19-0.21 s at these speeds.
awk '/: (pitch_forward|pitch_backward|roll) at / { for (i = 1; i <= NF; ++i) if ($i == "dt") dt = $(i + 1) + 0;
       if (dt < 0.08 || dt > 0.35) { print "dt out of 0.08-0.35 s: " $0; bad = 1 } } END { exit bad }' "$out/fit.log" \
  || fail "a transition time is implausible"
echo "ok: $(grep -F 'recording,' "$out/fit.log")"

fly bangbang "$src/deploy/scenarios/forward.yaml" bangbang
fly comp "$src/deploy/scenarios/forward.yaml" bangbang-comp --set "guidance.transition_file=$out/fit.yaml"
grep -qF "transition models of this vehicle from $out/fit.yaml" "$out/comp/logs/guidance.log" || fail "guidance did not use the fit"
"$cli" compare "$out/bangbang" "$out/comp" --expect "bangbang-comp.overshoot_m < bangbang.overshoot_m" \
  || fail "compensation on the recording's fit does not cut the overshoot"
