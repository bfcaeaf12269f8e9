#!/usr/bin/env bash
# `swiftlet ctl` against a running real-time launch: a swap, the client's and each of the
# launcher's refusals with exit code 2 and its message, a restart;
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
# Refusals: the client's own (argument count), then each of the launcher's, checked by its
# message so that a refusal the client makes up cannot pass for the launcher's.
"$cli" ctl swap guidance --domain "$domain" 2> /dev/null; rc=$?
[ $rc -eq 2 ] || fail "swap with one component: exit $rc, expected 2"
refused() {  # the message the launcher must answer with, then the ctl arguments
  local text="$1"; shift
  "$cli" ctl "$@" --domain "$domain" 2> "$out/refused.err"; local rc=$?
  [ $rc -eq 2 ] || fail "ctl $*: exit $rc, expected 2 ($(cat "$out/refused.err"))"
  grep -qF -- "$text" "$out/refused.err" || fail "ctl $*: no '$text' in: $(cat "$out/refused.err")"
}
refused "start pid: it is running already" start pid
refused "swap guidance: no replacement 'nosuch'" swap guidance nosuch
refused "swap pid attitude: attitude is running already" swap pid attitude
refused "the plant cannot be stopped by hand" stop plant
sleep 2
refused "kill guidance: it is not running" kill guidance
refused "stop guidance: it is not running" stop guidance
"$cli" ctl restart pid --domain "$domain" --timeout 30 || fail "restart pid failed"
# The scenario flies 60 s, room for every step above under load (2026-12-23, under ASan, they
# took longer than the 14 s it flew then, and the last ctl found no launcher); Ctrl-C ends it.
kill -0 $launch 2> /dev/null || fail "the launch ended before the steps above were done"
kill -INT $launch
wait $launch; rc=$?
[ $rc -eq 1 ] || fail "the launch exited $rc after Ctrl-C, expected 1"
grep -q '"outcome": "interrupted"' "$out/run/metrics.json" || fail "the run did not end interrupted"
grep -q '"from": "guidance"' "$out/run/metrics.json" && grep -q '"to": "pid"' "$out/run/metrics.json" ||
  fail "no guidance -> pid handover in metrics.json"
echo "ctl test: swap, refusals and restart done; handovers: $(grep -c '"gap_ms"' "$out/run/metrics.json")"
