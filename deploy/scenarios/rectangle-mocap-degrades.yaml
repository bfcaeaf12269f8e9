# The rectangle circuit with a link that degrades in flight: at 6 s the mocap rate drops from
# 120 Hz to 10 Hz, and at 9 s the WiFi latency rises to 50 ms with 20 % dropout (faults that set
# mocap parameters at run time, deterministic in lockstep).
description: rectangle; mocap drops to 10 Hz at 6 s, then 50 ms latency and 20 % dropout at 9 s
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
faults:
  - {at_s: 6.0, set: "mocap.mocap.rate_hz=10"}
  - {at_s: 9.0, set: "mocap.mocap.latency_s=0.05"}
  - {at_s: 9.0, set: "mocap.mocap.dropout_probability=0.2"}
expect:
  outcome: completed
  laps.length: {min: 3}
# Vehicle: sized for the thesis's Bebop (the default vehicle:); docs/vehicles.md says what
# to check before flying it with another (--vehicle FILE).
