# Hot-standby test course: take off, an 8 m leg out (long enough to lose the primary guidance
# mid-leg and let the standby finish it), and back.
id: 11
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: out, p_W: [8, 0, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0}
  - {name: back, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
