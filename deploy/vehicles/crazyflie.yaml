# Bitcraze Crazyflie 2.1 class nano quadcopter (~27 g, 92 mm motor to motor). Sources:
#   [B]  Bitcraze, Crazyflie 2.1 datasheet: take-off weight 27 g, 92 mm motor-to-motor diagonal.
#   [F]  J. Förster, "System Identification of the Crazyflie 2.0 Nano Quadrocopter", BSc thesis,
#        ETH Zurich, 2015: inertia, thrust and torque coefficients, linear aerodynamic drag.
#   [P]  J. Panerati et al., "Learning to Fly - a Gym Environment with PyBullet Physics for
#        Reinforcement Learning of Multi-agent Quadcopter Control", IROS 2021 (its cf2x model
#        takes [F]'s coefficients, per rpm: kf 3.16e-10 N/rpm^2, km 7.94e-12 N m/rpm^2, and a
#        thrust-to-weight of 2.25).
# "estimate" marks a judgement for a vehicle of this class, not an identified value.
# Keys, units, ranges and the derived quantities: docs/vehicles.md. Every key is required.
# Flies the Table III primitives and the rectangle as they are (docs/vehicles.md says why).

mass_kg: 0.027                          # kg [B]
inertia_kgm2: [1.395e-5, 1.436e-5, 2.173e-5]  # kg m^2 [Ixx, Iyy, Izz] FRD [F]
arm_length_m: 0.046                     # m, half the 92 mm motor-to-motor diagonal [B]
rotor_azimuth_deg: [-45, 45, 135, -135] # deg from the nose toward the right: X layout, rotors numbered
                                        #   as in bebop.yaml (front-left, front-right, rear-right, rear-left)
rotor_spin: [-1, 1, -1, 1]              # +1 clockwise seen from above; diagonal pairs, mirrored from
                                        #   bebop.yaml (front-left CCW); estimate, check your airframe

rotor_thrust_coefficient: 2.88e-8       # N/(rad/s)^2 = 3.16e-10 N/rpm^2 * (60 / 2 pi)^2 [F, P]
rotor_torque_coefficient: 7.24e-10      # N m/(rad/s)^2 = 7.94e-12 N m/rpm^2 * (60 / 2 pi)^2 [F, P]
rotor_inertia_kgm2: 2.0e-8              # kg m^2, 45 mm propeller (~0.25 g) + rotor of a 7 mm motor; estimate
rotor_time_constant_s: 0.02             # s, first-order motor response; estimate (coreless motors of this
                                        #   size respond in tens of ms)
rotor_speed_min_radps: 400.0            # rad/s (~3800 rpm) in-flight idle, thrust 0.07 W; estimate
rotor_speed_max_radps: 2275.0           # rad/s (~21700 rpm): with the thrust coefficient, max T/W 2.25 [P];
                                        #   hover at 1516 rad/s

drag_coefficient_kgps: 0.0056           # kg/s, linear drag F = -Cd v: [F]'s K_aero,xy 9.1785e-7 kg/rad times
                                        #   the sum of the four hover rotor speeds (4 x 1516 rad/s)
max_tilt_deg: 60.0                      # deg; estimate, inside acos(1 / 2.25) = 63.6 deg at full thrust
max_roll_pitch_rate_degps: 720.0        # deg/s; estimate
max_yaw_rate_degps: 400.0               # deg/s; estimate
gravity_mps2: 9.81                      # m/s^2
