# One lap of the rectangle circuit (flightplans/rectangle.yaml): the short real-time flight of
# the two-host runs (docs/hosts.md), which a loaded 2-core machine flies in about 15 s.
id: 12
laps: 1
loop_start: 1
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0, controller: pid}
  - {name: corner 1, p_W: [3, 0, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 2, p_W: [3, 4, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 3, p_W: [0, 4, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
  - {name: corner 4, p_W: [0, 0, -1], speed_mps: 2, acceptance_radius_m: 0.7, heading_deg: 0}
# Sized for the thesis's Bebop, as the rectangle.
