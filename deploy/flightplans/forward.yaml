# Thesis Table III "Forward": rest to rest, 2.5 m along the nose. Take-off to 1 m first (PID).
id: 1
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: target, p_W: [2.5, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
