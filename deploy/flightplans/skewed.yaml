# Thesis Part I Fig. 1 and Part III Fig. 4.6: 15 m forward and 5 m sideways, rest to rest.
id: 9
waypoints:
  - {name: take-off, p_W: [0, 0, -1], speed_mps: 0, acceptance_radius_m: 0.15, heading_deg: 0, controller: pid}
  - {name: target, p_W: [15, 5, -1], speed_mps: 0, acceptance_radius_m: 0.3, heading_deg: 0}
# Sized for the thesis's Bebop; docs/vehicles.md says which shipped vehicles fly it as it is.
