# Attitude steps flown by `./swiftlet demo` over the plant and the INDI attitude loop.
# Angles in degrees (human-facing file), times in seconds. Each step holds its attitude for
# duration_s; errors are judged after settle_s. max_error_deg (optional) is the largest allowed
# attitude error (angle of the rotation from measured to desired) after settling.
altitude_m: 1.0        # m above the ground, held by the sequence's own thrust loop
takeoff_s: 3.0         # s, climb from the ground to altitude_m, level
steps:
  - {name: hover, duration_s: 5.0, settle_s: 0.0, max_error_deg: 2.0}
  - {name: roll +20, duration_s: 1.0, roll_deg: 20, max_error_deg: 3.0}
  - {name: level, duration_s: 1.5}
  - {name: roll -20, duration_s: 1.0, roll_deg: -20, max_error_deg: 3.0}
  - {name: level, duration_s: 1.5}
  - {name: pitch +20, duration_s: 1.0, pitch_deg: 20, max_error_deg: 3.0}
  - {name: level, duration_s: 1.5}
  - {name: pitch -20, duration_s: 1.0, pitch_deg: -20, max_error_deg: 3.0}
  - {name: level, duration_s: 1.5}
  - {name: yaw +45, duration_s: 2.0, yaw_deg: 45, settle_s: 1.0, max_error_deg: 3.0}
  - {name: yaw 0, duration_s: 2.0, yaw_deg: 0, settle_s: 1.0, max_error_deg: 3.0}
