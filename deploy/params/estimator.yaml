# Estimator process (swiftlet_estimator): the thesis's complementary filter (Part I, VI-A,
# eq. 4) for position and velocity; roll and pitch from the IMU, heading from mocap. Every key
# with its default. Tuning: tests/estimator/test_flight.cpp (prints the RMS figures).

loop_rate_hz: 1024                    # Hz, polling loop; predicts with every new IMU sample, publishes one estimate per tick with new IMU data
# vehicle_file is the run's vehicle: the launcher sets it from the scenario's `vehicle:` or --vehicle
# (by hand: --set vehicle_file=vehicles/bebop.yaml). A different one here would be refused.
model:                                # deliberate error of the eq. 4a model, a factor on the vehicle file
  mass_scale: 1.0                     # -, modelled mass / true mass
  drag_scale: 1.0                     # -, modelled drag coefficient / true drag coefficient

estimator:
  type: complementary                 # estimator implementation (one so far)
  dt_min_s: 0.0001                    # s, IMU dt (from stamps) is clamped to [dt_min_s, dt_max_s]
  dt_max_s: 0.02                      # s
  complementary:
    alpha_position: 0.8               # -, eq. 4c: weight of the predicted position per mocap sample
    alpha_velocity: 0.85              # -, eq. 4b: weight of the predicted velocity per mocap sample
    velocity_at_midpoint: true        # compare the differentiated mocap velocity with the estimate at the interval's midpoint
    velocity_max_gap_s: 0.25          # s, two samples further apart give no velocity measurement
    accel_reference_tau_s: 0.05       # s, low-pass of the estimate's acceleration the accelerometer is compared with; 0: gravity only
    max_tilt_deg: 80                  # deg, the hover-thrust model saturates at this tilt
    history_s: 0.5                    # s, state history for applying late mocap samples at their stamp
    attitude:
      accel_gain: 0.5                 # 1/s, accelerometer correction of roll and pitch
      gyro_bias_gain: 0.3             # 1/s^2, integral gain of the gyro bias estimate (0: none)
      gyro_bias_limit_radps: 0.1      # rad/s, clamp of the bias estimate per axis
      alpha_heading: 0.9              # -, weight of the predicted heading per mocap sample
  gate:
    jump_gate_m: 1.0                  # m, a sample further than this from the last accepted one ...
    jump_gate_speed_mps: 10.0         # m/s, ... plus this speed times the time since it, is a jump
    max_delay_s: 0.25                 # s, a sample stamped this long before the newest IMU sample is too late
  outage:
    outage_s: 0.5                     # s, without an accepted mocap sample for this long: position_trusted = false
    recovery_samples: 5               # -, consecutive accepted samples that restore trust
