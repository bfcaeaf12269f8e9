# The 3 m x 4 m rectangle circuit of the original onboard code: 2 m/s at the corners, 0.7 m
# acceptance radius, fixed heading, three laps, 120 Hz mocap.
description: rectangle circuit 3 m x 4 m, 2 m/s at the corners, three laps
flightplan: flightplans/rectangle.yaml
controller: bangbang
timeout_s: 60
settle_s: 0.5
arena: {min: [-4, -4, -4], max: [7, 8, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  laps.length: {min: 3}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); the Table III primitives and the
# rectangle suit every shipped vehicle as they are (--vehicle FILE; docs/vehicles.md says why).
