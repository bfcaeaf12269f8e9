# Towards the north wall of geofence-hold.yaml's 4 m arena: every waypoint lies inside it, but
# passing the second at 3 m/s carries the vehicle about 0.6 m on (braking at 30 deg), through
# the wall. Guidance's in-flight geofence brakes and holds inside instead.
id: 11
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: near the wall, p_W: [3.7, 0, -1], speed_mps: 3, acceptance_radius_m: 0.3, heading_deg: 0}
  - {name: back, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
