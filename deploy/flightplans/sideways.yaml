# Thesis Table III "Sideways": rest to rest, 2.5 m to the right (roll is the critical axis).
id: 3
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: target, p_W: [0, 2.5, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
