#!/usr/bin/env bash
# Ground and vehicle on two hosts (docs/hosts.md): two network namespaces joined by a veth pair,
# made here and removed on exit however the test ends; then each scenario given is launched in
# real time with the launcher, the recorder and the mock Motive server on the ground and the
# onboard pipeline on the vehicle, and must complete with its expect: block, NatNet poses and
# motor commands recorded. The NatNet sockets bind 10.77.0.1 and 10.77.0.2, which exist only in
# their own namespaces, so a component on the wrong host would fail the run. Without root or without network namespaces it exits 77 (skipped).
# usage: hosts.sh SWIFTLET_CLI OUT_DIR DOMAIN SCENARIO... (the scenarios name the hosts below)
set -uo pipefail
cli="$1"; out="$2"; domain="$3"; shift 3
ground=swiftlet-ground; vehicle=swiftlet-vehicle; link_g=swiftlet-g; link_v=swiftlet-v
source "$(dirname "$0")/checks.sh"

skip() { echo "hosts test: skipped: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to make network namespaces (ip netns add)"
command -v ip > /dev/null || skip "no ip tool (iproute2)"
ip netns list > /dev/null 2>&1 || skip "ip netns is not available: $(ip netns list 2>&1 | head -1)"

teardown() {
  ip netns del "$ground" 2> /dev/null  # takes its end of the veth pair, and so the pair, with it
  ip netns del "$vehicle" 2> /dev/null
  ip link del "$link_g" 2> /dev/null
}
rm -rf "$out"; mkdir -p "$out"
teardown  # what a test killed before its trap ran left behind
trap teardown EXIT
ip netns add "$ground" 2> "$out/netns.err" || skip "ip netns add failed: $(cat "$out/netns.err")"
ip netns add "$vehicle" || exit 1
ip link add "$link_g" type veth peer name "$link_v" || skip "no veth pairs on this kernel"
ip link set "$link_g" netns "$ground" && ip link set "$link_v" netns "$vehicle" || exit 1
ip -n "$ground" addr add 10.77.0.1/24 dev "$link_g" && ip -n "$vehicle" addr add 10.77.0.2/24 dev "$link_v" || exit 1
for ns in "$ground" "$vehicle"; do ip -n "$ns" link set lo up || exit 1; done
ip -n "$ground" link set "$link_g" up && ip -n "$vehicle" link set "$link_v" up || exit 1
# Fast DDS sends discovery multicast with IP_MULTICAST_IF on each interface, so no multicast
# route is needed. The flight counts on the link being up (carrier on both ends).
for i in $(seq 50); do
  ip -n "$vehicle" -br link show "$link_v" | grep -q LOWER_UP && ip -n "$ground" -br link show "$link_g" | grep -q LOWER_UP && break
  sleep 0.1
done
ip -n "$vehicle" -br link show "$link_v" | grep -q LOWER_UP || { echo "hosts test: the veth pair has no carrier"; exit 1; }

metric() {  # run dir, python expression on metrics.json as m
  python3 -c "import json,sys; m=json.load(open(sys.argv[1]+'/metrics.json')); sys.exit(0 if ($2) else 1)" "$1"
}
for scenario in "$@"; do
  name=$(basename "$scenario" .yaml); run="$out/$name"
  "$cli" launch "$scenario" --quiet --no-report --domain "$domain" --out "$run" > "$out/$name.log" 2>&1
  rc=$?
  [ $rc -eq 0 ] || { echo "$name: launch exit $rc"; tail -n 30 "$out/$name.log"; }
  check "$name: launch completed with its expectations (exit 0)" [ $rc -eq 0 ]
  check "$name: outcome completed" metric "$run" "m['outcome'] == 'completed'"
  check "$name: NatNet poses reached the vehicle's estimator" metric "$run" "m['topics']['mocap/pose']['count'] > 100"
  check "$name: motor commands with a mocap origin (e2e latency)" metric "$run" "(m['e2e_latency_us'] or {}).get('p50', 0) > 0"
  # The veth hop, from the ground's send of a NatNet frame to the vehicle's mocap/pose: the two
  # namespaces share this machine's clock (natnet.server_clock: system).
  check "$name: the NatNet hop's latency (natnet_hop_us) was measured" metric "$run" \
    "0 < (m['natnet_hop_us'] or {}).get('p50', 0) < (m['e2e_latency_us'] or {}).get('p50', 0)"
  if grep -q "^discovery: server" "$scenario"; then
    # Clients of the server send no multicast discovery: the run depends on the server.
    check "$name: the discovery server ran" grep -q "Server is running" "$run/logs/discovery-server.out"
  fi
  if grep -q "link_down" "$scenario"; then
    check "$name: the link went down and came up" python3 -c "
import sqlite3, sys
ev = [d for (d,) in sqlite3.connect(sys.argv[1]).execute('SELECT detail FROM events ORDER BY t_ns')]
sys.exit(0 if any(d.startswith('link $link_g down') for d in ev) and '$link_g up' in ev else 1)" "$run/recording.sqlite"
    # No frame for longer than the estimator's outage_s (0.5 s): guidance holds, then resumes.
    check "$name: guidance held on the untrusted estimate" grep -q "estimate not trusted: holding" "$run/logs/guidance.log"
    check "$name: guidance resumed the flightplan" grep -q "trusted again after .*resuming" "$run/logs/guidance.log"
  fi
done
finish "hosts test"
