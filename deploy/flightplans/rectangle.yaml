# The original onboard circuit: a 3 m x 4 m rectangle at 1 m, 2 m/s at each corner, 0.7 m
# acceptance radius, heading fixed north. Waypoint 0 (take-off) flies once; laps repeat 1-4.
id: 7
laps: 3
loop_start: 1
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0, controller: pid}
  - {name: corner 1, p_W: [3, 0, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 2, p_W: [3, 4, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 3, p_W: [0, 4, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 4, p_W: [0, 0, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
