# Hot standby: two guidance processes fly the same flightplan; the attitude loop follows the
# stronger live one (bang-bang at 20, PID at 10). The primary is killed (SIGKILL) mid-leg; the
# standby takes over within the ownership lease and finishes the leg; the primary restarts,
# continues at the waypoint the standby reports, and takes ownership back.
description: primary guidance killed mid-leg, PID standby takes over, primary restarts and retakes ownership
flightplan: flightplans/failover.yaml
controller: bangbang
timeout_s: 30
settle_s: 1.0
arena: {min: [-4, -4, -4], max: [10, 4, 0.5]}
# udp for every process, since one is killed: why, in docs/architecture.md (Transports).
transport: udp
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml, set: {ownership_strength: 20, peer_wait_s: 0.05}}
  standby:
    executable: guidance
    params: params/guidance_indoor.yaml
    set: {guidance.controller: pid, ownership_strength: 10, peer_wait_s: 0.05}
  attitude: {}
faults:
  - {at_s: 2.5, kill: guidance, restart_after_s: 1.0}
expect:
  outcome: completed
  handovers.length: {min: 2, max: 2}
  handovers[0].from: guidance
  handovers[0].to: standby
  handovers[0].gap_ms: {max: 50}
  handovers[0].altitude_loss_m: {max: 0.1}
  handovers[1].to: guidance
  handovers[1].gap_ms: {max: 50}
  handovers[1].altitude_loss_m: {max: 0.1}
  legs[1].min_distance_m: {max: 0.3}
  legs[2].min_distance_m: {max: 0.3}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
