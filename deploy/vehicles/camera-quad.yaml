# A 0.9 kg camera quadcopter on a 450 mm frame with 10-inch propellers: heavier and, for its
# mass, much less draggy than the Bebop (Cd/m 0.33 1/s against 1.26 1/s), and with a
# thrust-to-weight of 2 its full-thrust level-flight limit acos(1/2) = 60 deg is below the
# Bebop's 70 deg tilt limit, so the thrust binds where the Bebop's tilt limit does.
# Sources:
#   [I]  swiftlet issue 15: the new user's vehicle, 0.9 kg and a drag coefficient of 0.3 kg/s.
#   [D]  DJI Flame Wheel F450 frame: 450 mm motor-to-motor diagonal, 10-inch propellers.
# "estimate" marks a judgement for a vehicle of this class, not an identified value.
# Keys, units, ranges and the derived quantities: docs/vehicles.md. Every key is required.
# Flies the Table III primitives and the rectangle as they are (docs/vehicles.md says why).

mass_kg: 0.9                            # kg [I]
inertia_kgm2: [6.0e-3, 6.0e-3, 1.1e-2]  # kg m^2 [Ixx, Iyy, Izz] FRD; estimate for 0.9 kg on a 450 mm frame
arm_length_m: 0.225                     # m, half the 450 mm diagonal [D]
rotor_azimuth_deg: [-45, 45, 135, -135] # deg from the nose toward the right, X layout as in bebop.yaml
rotor_spin: [1, -1, 1, -1]              # +1 clockwise seen from above, as in bebop.yaml

rotor_thrust_coefficient: 4.9e-6        # N/(rad/s)^2; estimate for a 10x4.5" propeller, chosen with
                                        #   rotor_speed_max_radps for max T/W 2.0; hover at 672 rad/s
rotor_torque_coefficient: 9.8e-8        # N m/(rad/s)^2; estimate, torque/thrust ratio 0.02 m
rotor_inertia_kgm2: 6.0e-5              # kg m^2, ~12 g 10" propeller + motor bell; estimate
rotor_time_constant_s: 0.03             # s, first-order motor response; estimate (larger motors, slower
                                        #   than the Bebop's)
rotor_speed_min_radps: 200.0            # rad/s (~1900 rpm) in-flight idle, thrust 0.09 W; estimate
rotor_speed_max_radps: 950.0            # rad/s (~9100 rpm); estimate

drag_coefficient_kgps: 0.3              # kg/s, linear drag F = -Cd v [I]
max_tilt_deg: 55.0                      # deg; estimate, below the 60 deg full-thrust level-flight limit
max_roll_pitch_rate_degps: 220.0        # deg/s; estimate
max_yaw_rate_degps: 120.0               # deg/s; estimate
gravity_mps2: 9.81                      # m/s^2
