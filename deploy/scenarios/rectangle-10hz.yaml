# The rectangle circuit with the thesis's reduced feedback: mocap at 10 Hz.
description: rectangle circuit with 10 Hz mocap
flightplan: flightplans/rectangle.yaml
controller: bangbang
timeout_s: 60
settle_s: 0.5
arena: {min: [-4, -4, -4], max: [7, 8, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml, set: {mocap.rate_hz: 10}}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  laps.length: {min: 3}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
