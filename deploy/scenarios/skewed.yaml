# Thesis Fig. 1: 15 m forward and 5 m sideways, rest to rest, Table I limits.
description: skewed 15 m + 5 m flight at the Table I limits
flightplan: flightplans/skewed.yaml
controller: bangbang
timeout_s: 30
settle_s: 1.0
arena: {min: [-5, -10, -6], max: [30, 15, 0.5]}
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
