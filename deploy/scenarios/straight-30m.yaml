# Thesis Fig. 2: 30 m straight, rest to rest, with the Table I limits (70 deg); the switching time
# converges to about 1.9 s.
description: 30 m straight at the Table I limits
flightplan: flightplans/straight-30m.yaml
controller: bangbang
timeout_s: 30
settle_s: 1.0
arena: {min: [-5, -10, -6], max: [45, 10, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {}
  attitude: {}
expect:
  outcome: completed
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
