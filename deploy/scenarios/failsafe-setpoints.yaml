# Failsafe: guidance is killed while the vehicle hovers at its target. The attitude loop sees its
# setpoints go stale, levels at hover thrust for 1 s, then descends at 0.5 m/s and lands.
# Real time, so that the attitude loop sees the setpoints stop as a flight computer would.
description: guidance killed in flight; the attitude loop levels, hovers, descends and lands
mode: realtime
flightplan: flightplans/forward.yaml
controller: pid
end: duration
timeout_s: 12
crash_speed_mps: 1.0
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
# udp for every process, since one is killed: why, in docs/architecture.md (Transports).
transport: udp
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
faults:
  - {at_s: 6.0, kill: guidance}
expect:
  outcome: completed
  max_touchdown_speed_mps: {min: 0.35, max: 0.65}  # the configured rate (the attitude failsafe's descent rate, 0.5 m/s; wider: it flies in real time)
  final_position_m[2]: {min: -0.1}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
