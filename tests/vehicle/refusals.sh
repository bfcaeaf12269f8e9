#!/usr/bin/env bash
# The launcher refuses, with exit code 2 and a message naming the file and the key, before any
# component starts: a vehicle file that cannot fly, components given different vehicle files,
# bangbang-comp for a vehicle without a transition fit, a PID tuning file that does not exist. And a vehicle a user writes is flown
# with every component on it.
# usage: refusals.sh SWIFTLET_CLI SOURCE_DIR OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; src="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
expect_refusal() {  # name, text the message must hold, launch arguments...
  local name="$1" text="$2"; shift 2
  "$cli" launch "$src/deploy/scenarios/forward.yaml" --lockstep --compose --quiet --domain "$domain" \
    --out "$out/$name" "$@" > "$out/$name.log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] || { cat "$out/$name.log"; fail "$name: exit code $rc, wanted 2"; }
  grep -qF -- "$text" "$out/$name.log" || { cat "$out/$name.log"; fail "$name: no '$text' in the message"; }
  echo "ok: $name: $(grep -F -- "$text" "$out/$name.log" | head -1)"
}

# The issue's new user: the Bebop file at 0.9 kg and 0.3 kg/s cannot hold 70 deg.
sed 's/^mass_kg: .*/mass_kg: 0.9/; s/^drag_coefficient_kgps: .*/drag_coefficient_kgps: 0.3/' \
  "$src/deploy/vehicles/bebop.yaml" > "$out/my.yaml"
expect_refusal tilt "$out/my.yaml: key 'max_tilt_deg'" --vehicle "$out/my.yaml"
grep -v '^rotor_spin:' "$out/my.yaml" > "$out/no-spin.yaml"
expect_refusal missing "$out/no-spin.yaml: key 'rotor_spin' is missing" --vehicle "$out/no-spin.yaml"
sed -i 's/^max_tilt_deg: .*/max_tilt_deg: 45/' "$out/my.yaml"
expect_refusal mismatch "component 'estimator' is given vehicle_file" --vehicle "$out/my.yaml" \
  --set estimator.vehicle_file=vehicles/bebop.yaml
expect_refusal no-fit "bangbang-comp needs this vehicle's transition fit" --vehicle "$out/my.yaml" \
  --controller bangbang-comp
expect_refusal no-pid-file "key 'pid_file': $out/none.pid.yaml does not exist" --vehicle "$out/my.yaml" \
  --set "guidance.pid_file=$out/none.pid.yaml"

# Flown, every component on it (the start-up log of each names the file and its mass).
"$cli" launch "$src/deploy/scenarios/forward.yaml" --lockstep --compose --quiet --domain "$domain" \
  --vehicle "$out/my.yaml" --controller bangbang --out "$out/flown" > "$out/flown.log" 2>&1 \
  || { cat "$out/flown.log"; fail "my.yaml: the flight failed"; }
for c in plant estimator guidance attitude; do
  grep -qF "vehicle $out/my.yaml: mass 0.9 kg" "$out/flown/logs/$c.log" || fail "$c does not log my.yaml"
done
grep -q "mass_kg: 0.9" "$out/flown/model.yaml" || fail "model.yaml does not record the vehicle"
echo "ok: my.yaml flown by plant, estimator, guidance and attitude"
# Without a PID tuning of its own, guidance says so and how to make one.
grep -qF "pid: no tuning for this vehicle ($out/my.pid.yaml)" "$out/flown/logs/guidance.log" \
  || fail "guidance does not warn that my.yaml has no PID tuning"
echo "ok: guidance warns that my.yaml has no PID tuning"
