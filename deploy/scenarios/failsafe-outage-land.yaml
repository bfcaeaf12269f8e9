# Failsafe: mocap goes dark for good during the flight. The estimator flags its position as not
# trusted after 0.5 s; guidance stops the leg, holds on the estimate for 2 s, then lands.
description: mocap outage from 4 s on; guidance holds, then lands on the estimate
flightplan: flightplans/forward.yaml
controller: bangbang
end: duration
timeout_s: 14
crash_speed_mps: 1.0
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml, set: {mocap.outages: "4.0:100"}}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  max_touchdown_speed_mps: {min: 0.4, max: 0.6}  # the configured rate (guidance's untrusted.land_rate_mps, 0.5 m/s)
  final_position_m[2]: {min: -0.1}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
