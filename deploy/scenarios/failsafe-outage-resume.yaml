# Failsafe: a 1.2 s mocap outage while hovering after take-off. Guidance holds on the estimate
# and resumes the flightplan when mocap returns, before its 2 s landing limit.
description: 1.2 s mocap outage; guidance holds, then resumes and completes the leg
flightplan: flightplans/forward.yaml
controller: bangbang
timeout_s: 20
settle_s: 1.0
crash_speed_mps: 1.0
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml, set: {mocap.outages: "2.0:1.2"}}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  legs[-1].min_distance_m: {max: 0.15}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
