# Thesis Part I section IV / Fig. 2: 30 m straight, rest to rest, Table I limits (70 deg).
id: 8
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: target, p_W: [30, 0, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
