# Integration test: hover for 5 s with attitude error below 2 deg, then a 20 deg pitch step.
altitude_m: 1.0
takeoff_s: 3.0
steps:
  - {name: hover, duration_s: 5.0, settle_s: 0.0, max_error_deg: 2.0}
  - {name: pitch +20, duration_s: 1.5, pitch_deg: 20, settle_s: 0.6, max_error_deg: 4.0}
  - {name: level, duration_s: 1.5, settle_s: 0.6, max_error_deg: 4.0}
