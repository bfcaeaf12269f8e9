# Integration test: plant, mocap, estimator and attitude over DDS; the vehicle hovers for 5 s on
# the estimator's attitude and position (the demo holds the start position on estimator/state).
altitude_m: 1.0
takeoff_s: 3.0
hold_position: true
steps:
  - {name: hover, duration_s: 5.0, settle_s: 0.0, max_error_deg: 3.0, max_position_error_m: 0.3}
