# Swapping guidance by hand in real time: bang-bang flies the failover course; a PID guidance
# named `pid` is ready but not started. From another terminal (the domain is printed at start):
#   ./swiftlet ctl swap guidance pid --domain N     start pid, stop guidance once pid is up
#   ./swiftlet ctl restart pid --domain N           end pid and start it again
# The recording and metrics.json's handovers show who flew when.
description: real-time guidance swap by hand (swiftlet ctl), bang-bang primary and a PID replacement
mode: realtime
flightplan: flightplans/failover.yaml
controller: bangbang
end: duration
# Time for someone to type a few `swiftlet ctl` commands; Ctrl-C ends it sooner.
timeout_s: 60
arena: {min: [-4, -4, -4], max: [10, 4, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml, set: {ownership_strength: 20, peer_wait_s: 0.05}}
  pid:
    executable: guidance
    params: params/guidance_indoor.yaml
    set: {guidance.controller: pid, ownership_strength: 10, peer_wait_s: 0.05}
    start: false
  attitude: {}
expect:
  outcome: completed
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
