#!/usr/bin/env bash
# The attacks of issue 17 on a real-time rectangle, from a second "terminal" on the run's domain.
#   secured:   launched with --secure (a keystore made for the scenario). A participant without
#              credentials sees no topic, its `ctl kill attitude` reaches no launcher and its
#              motor-command writer matches no reader; the mocap's enclave cannot make a writer on
#              attitude/motor_command or guidance/attitude_setpoint, nor `param set` (exit 2, "not
#              permitted by the keystore's permissions"); the operator's `param set` works; the
#              flight completes, and metrics.json says "secured": true.
#   unsecured: the same attacks without credentials succeed: the topics are listed, `param set` is
#              applied, the intruder's writers reach the plant and the attitude loop, and
#              `ctl kill attitude` brings the vehicle down (the run does not complete).
# usage: secure_flight.sh secured|unsecured SWIFTLET_CLI SECURITY_PROBE SCENARIO OUT_DIR DOMAIN
set -uo pipefail
args=("$@")
mode="$1"; cli="$2"; probe="$3"; scenario="$4"; out="$5"; domain="$6"
source "$(dirname "$0")/checks.sh"
unset SWIFTLET_KEYSTORE
rm -rf "$out"; mkdir -p "$out"
ks="$out/ks"
secure=()
if [ "$mode" = secured ]; then
  "$cli" keys create "$ks" --scenario "$scenario" > "$out/keys.log" 2>&1 || { cat "$out/keys.log"; exit 1; }
  secure=(--secure "$ks")
fi
"$cli" launch "$scenario" --realtime --no-report --domain "$domain" --out "$out/run" "${secure[@]}" \
  > "$out/launch.log" 2>&1 &
launch=$!
# Into the flight: every process discovered (the launcher waits for that; a secured start may
# restart a process whose handshake was lost, docs/security.md) and the first leg begun.
for _ in $(seq 600); do grep -q "discovered: every component" "$out/launch.log" && break; sleep 0.1; done
sleep 2

expect_rc() {  # what, expected exit code, stderr file, command...
  local what="$1" want="$2" err="$3"; shift 3
  "$@" > "$err.out" 2> "$err"; local rc=$?
  check "$what: exit $rc (expected $want) $(head -c 300 "$err")" test $rc -eq "$want"
}
mentions() { grep -qF -- "$2" "$1" || { echo "  no '$2' in: $(cat "$1")"; return 1; }; }

if [ "$mode" = secured ]; then
  "$cli" topic list --domain "$domain" --wait 2 > "$out/list-anonymous.txt" 2>&1
  check "no credentials: no topic seen" mentions "$out/list-anonymous.txt" "no topics discovered"
  "$cli" topic list --domain "$domain" --wait 2 --keystore "$ks" > "$out/list-operator.txt" 2>&1
  check "operator: sees attitude/motor_command" mentions "$out/list-operator.txt" "attitude/motor_command"
  # Early, while the flight surely lasts: the checks below take 10-15 s of a 16 s flight.
  expect_rc "operator: param set works" 0 "$out/param-operator.err" \
    "$cli" param set mocap.mocap.latency_s 0.011 --domain "$domain" --keystore "$ks" --timeout 10
  expect_rc "no credentials: ctl kill attitude reaches no launcher" 1 "$out/kill.err" \
    "$cli" ctl kill attitude --domain "$domain" --timeout 2
  expect_rc "no credentials: a motor-command writer matches no reader" 1 "$out/anon-motor.err" \
    "$probe" "$domain" attitude/motor_command 2
  for topic in attitude/motor_command guidance/attitude_setpoint; do
    expect_rc "mocap's enclave: a writer on $topic is refused" 2 "$out/mocap-${topic//\//_}.err" \
      "$probe" "$domain" "$topic" 3 "$ks" mocap
    check "... not permitted, by name" mentions "$out/mocap-${topic//\//_}.err" \
      "not permitted by the keystore's permissions: enclave 'mocap' may not publish '$topic'"
  done
  expect_rc "mocap's enclave: param set refused" 2 "$out/param-mocap.err" \
    "$cli" param set mocap.mocap.latency_s 0.2 --domain "$domain" --keystore "$ks" --enclave mocap
  check "... not permitted to write param/request" mentions "$out/param-mocap.err" \
    "not permitted by the keystore's permissions: enclave 'mocap' may not publish 'param/request'"
  wait $launch; rc=$?
  check "the secured flight completes (launch exit $rc)" test $rc -eq 0
  check "metrics.json: outcome completed" grep -q '"outcome": "completed"' "$out/run/metrics.json"
  check "metrics.json: secured true" grep -q '"secured": true' "$out/run/metrics.json"
  check "the banner says secured" mentions "$out/launch.log" "secured by $ks"
else
  "$cli" topic list --domain "$domain" --wait 2 > "$out/list-anonymous.txt" 2>&1
  check "threat: without credentials every topic is seen" mentions "$out/list-anonymous.txt" "attitude/motor_command"
  expect_rc "threat: param set without credentials is applied" 0 "$out/param.err" \
    "$cli" param set mocap.mocap.latency_s 0.011 --domain "$domain" --timeout 10
  expect_rc "threat: a rogue setpoint writer reaches the attitude loop" 0 "$out/setpoint.err" \
    "$probe" "$domain" guidance/attitude_setpoint 5
  expect_rc "threat: a rogue motor-command writer reaches the plant" 0 "$out/motor.err" \
    "$probe" "$domain" attitude/motor_command 5
  expect_rc "threat: ctl kill attitude without credentials kills it" 0 "$out/kill.err" \
    "$cli" ctl kill attitude --domain "$domain" --timeout 10
  wait $launch; rc=$?
  check "the unsecured flight does not complete (launch exit $rc)" test $rc -ne 0
  check "metrics.json: not completed" bash -c "! grep -q '\"outcome\": \"completed\"' '$out/run/metrics.json'"
  check "metrics.json: secured false" grep -q '"secured": false' "$out/run/metrics.json"
fi
[ "$failed" -eq 0 ] || tail -20 "$out/launch.log"
# Fast DDS 2.9 now and then leaves a pair of secured participants unauthenticated for good (the
# launcher then misses a component's health, or the recorder the plant's topics): measured in 3
# of 8 secured runs on the 2-core VM, 2026-12-19 (docs/security.md, Known limits). Such a run is
# flown once more, and says so; any other failure, or a second one, fails the test.
handshake_lost() {
  grep -q "not every pair of secured participants found each other" "$out/launch.log" ||
    grep -q "no ground truth (sim/truth) in the recording" "$out/launch.log"
}
if [ "$failed" -ne 0 ] && [ "$mode" = secured ] && [ -z "${SECURE_FLIGHT_RETRY:-}" ] && handshake_lost; then
  echo "security.secured: a participant pair never authenticated (Fast DDS 2.9 handshake): flying once more"
  SECURE_FLIGHT_RETRY=1 exec bash "$0" "${args[@]}"
fi
finish "security.$mode"
