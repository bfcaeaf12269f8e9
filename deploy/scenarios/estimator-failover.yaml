# Hot-standby estimator: two estimators fuse the same IMU and mocap streams; guidance and the
# attitude loop follow the stronger live one (20 against 10). The primary is killed (SIGKILL)
# mid-leg; the standby's estimate, already converged, is followed within the ownership lease
# and the flight goes on.
description: primary estimator killed mid-leg, standby estimator takes over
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
  estimator: {params: params/estimator.yaml, set: {ownership_strength: 20}}
  standby:
    executable: estimator
    params: params/estimator.yaml
    set: {ownership_strength: 10}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
faults:
  - {at_s: 2.5, kill: estimator}
expect:
  outcome: completed
  # The guidance flew on the standby's estimates after the kill, and on nobody else's.
  estimate_handovers.length: {min: 1, max: 1}
  estimate_handovers[0].from: estimator
  estimate_handovers[0].to: standby
  estimate_handovers[0].at_s: {min: 2.5, max: 3.0}
  legs[1].min_distance_m: {max: 0.3}
  legs[2].min_distance_m: {max: 0.3}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
