# Guidance for the thesis's indoor flights (Cyberzoo): the original onboard code flew at 25 to 35
# deg saturation angles; 30 deg here.
guidance:
  vehicle:
    max_tilt_deg: 30
