#!/usr/bin/env bash
# `swiftlet ctl` against a running real-time launch: a swap, refusals with exit code 2, a restart;
# then the recording's handovers must show the swap.
# usage: ctl.sh SWIFTLET_CLI SCENARIO OUT_DIR DOMAIN
set -uo pipefail
cli="$1"; scenario="$2"; out="$3"; domain="$4"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "ctl test: $*"; cat "$out/launch.log"; exit 1; }
"$cli" launch "$scenario" --realtime --quiet --domain "$domain" --out "$out/run" > "$out/launch.log" 2>&1 &
launch=$!
sleep 4  # into the flight: take-off done, first leg under way
"$cli" ctl swap guidance pid --domain "$domain" --timeout 30 || fail "swap guidance pid failed"
"$cli" ctl kill nosuch --domain "$domain" 2> "$out/nosuch.err"; rc=$?
[ $rc -eq 2 ] || fail "kill nosuch: exit $rc, expected 2"
grep -q "allowed: plant, mocap, estimator, guidance, pid, attitude" "$out/nosuch.err" || fail "kill nosuch: $(cat "$out/nosuch.err")"
"$cli" ctl start pid --domain "$domain" 2> "$out/start.err"; rc=$?
[ $rc -eq 2 ] || fail "start pid while it runs: exit $rc, expected 2"
"$cli" ctl swap guidance --domain "$domain" 2> /dev/null; rc=$?
[ $rc -eq 2 ] || fail "swap with one component: exit $rc, expected 2"
sleep 2
"$cli" ctl restart pid --domain "$domain" --timeout 30 || fail "restart pid failed"
wait $launch || fail "the launch failed"
grep -q '"from": "guidance"' "$out/run/metrics.json" && grep -q '"to": "pid"' "$out/run/metrics.json" ||
  fail "no guidance -> pid handover in metrics.json"
echo "ctl test: swap, refusals and restart done; handovers: $(grep -c '"gap_ms"' "$out/run/metrics.json")"
