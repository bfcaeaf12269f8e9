# Guidance for the thesis's indoor flights (Cyberzoo): the original onboard code flew at 25 to 35
# deg saturation angles; 30 deg here. The vehicle (mass, drag, thrust) is the run's vehicle file,
# which the launcher passes as vehicle_file; 30 deg is within every shipped vehicle's max_tilt_deg.
guidance:
  vehicle:
    max_tilt_deg: 30
  model:                # deliberate model error, a factor on the vehicle file (docs/vehicles.md)
    mass_scale: 1.0     # -, mass guidance believes / true mass
    drag_scale: 1.0     # -, drag coefficient guidance believes / true drag coefficient
