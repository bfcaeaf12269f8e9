# `swiftlet mission send` against this real-time flight (tests/integration/mission_send.sh): the
# launcher's forward primitive, then the plan the test sends, which ends 1.5 m behind and 1 m to
# the right of the start. The expectations hold only if guidance flew the sent plan.
description: forward, then a flightplan sent by swiftlet mission send
mode: realtime
flightplan: flightplans/forward.yaml
controller: bangbang
end: duration
timeout_s: 25
arena: {min: [-6, -6, -4], max: [6, 6, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  final_position_m[0]: {min: -1.8, max: -1.2}
  final_position_m[1]: {min: 0.7, max: 1.3}
  flightplan_refusals.count: {min: 1, max: 1}
