# Issue 17: the geofence enforced in flight. The arena (guidance's geofence, passed by the
# launcher) ends 4 m north; the flightplan's second waypoint, 3.7 m north at 3 m/s, passes the
# flightplan checks but cannot be flown without crossing the wall. Guidance brakes when its stop
# point (0.1 s and the 60 deg tilt reversal at the current speed, then the full brake at 30 deg) comes within 0.2 m of the
# wall, and holds there: the run ends in a hold inside, not in a crash. With
# --set guidance.geofence.enforce=false the same run leaves the arena (scenario.geofence-hold.unenforced).
description: a flightplan that leads through the north wall ends in a hold inside the geofence
flightplan: flightplans/geofence-hold.yaml
controller: bangbang
end: duration
timeout_s: 8
arena: {min: [-4, -4, -4], max: [4, 4, 0.5]}
components:
  plant: {}
  mocap: {params: params/mocap.yaml}
  estimator: {params: params/estimator.yaml}
  guidance: {params: params/guidance_indoor.yaml}
  attitude: {}
expect:
  outcome: completed
  geofence_holds.count: {min: 1, max: 1}
  geofence_holds[0].p_m[0]: {max: 3.0}      # m north where the hold started: well before the wall
  final_position_m[0]: {min: 2.5, max: 3.8}  # m north: held inside the 4 m wall (completed: never outside it)
  final_position_m[2]: {max: -0.5}           # m down: still in the air, holding
  legs.count: {max: 2}                      # the waypoint back was never started
