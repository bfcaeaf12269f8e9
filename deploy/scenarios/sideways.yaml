# Thesis Table III motion primitive "sideways": rest to rest over about 2.5 m at a 30 deg saturation
# angle, 120 Hz mocap. Fly it with --controller bangbang, bangbang-comp or pid.
description: sideways rest to rest, indoor limits (30 deg), 120 Hz mocap
flightplan: flightplans/sideways.yaml
controller: bangbang
timeout_s: 20
settle_s: 1.5
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  legs[1].min_distance_m: {max: 0.15}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); the Table III primitives and the
# rectangle suit every shipped vehicle as they are (--vehicle FILE; docs/vehicles.md says why).
