# The forward primitive with 10 Hz mocap (the thesis's reduced-feedback flights).
description: forward rest to rest with 10 Hz mocap
flightplan: flightplans/forward.yaml
controller: bangbang
timeout_s: 20
settle_s: 1.5
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml, set: {mocap.rate_hz: 10}}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  legs[1].min_distance_m: {max: 0.2}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
