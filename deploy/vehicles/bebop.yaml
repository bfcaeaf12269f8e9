# Parrot Bebop-like quadcopter: the vehicle of the thesis (J. M. Westenberger, "Time-Optimal
# Control for Tiny Quadcopters", TU Delft, 2021), whose Table I gives mass, drag, thrust-to-weight
# and the attitude limits ("Table I" below). "estimate" marks a physically plausible value for a
# ~0.45 kg, ~33 cm Bebop-class vehicle that has not been identified on a real airframe.
# Keys, units, ranges and the derived quantities: docs/vehicles.md. Every key is required.
# The Table III primitives and the rectangle are sized for this vehicle.

mass_kg: 0.452                      # kg, Table I
inertia_kgm2: [1.8e-3, 1.9e-3, 3.3e-3]  # kg m^2 [Ixx, Iyy, Izz] FRD; estimate, Bebop-class order of magnitude
arm_length_m: 0.12                  # m, centre of mass to rotor axis, square X layout; estimate
rotor_azimuth_deg: [-45, 45, 135, -135]  # deg from the nose toward the right: front-left, front-right,
                                     #   rear-right, rear-left (Paparazzi's Bebop numbering)
rotor_spin: [1, -1, 1, -1]           # +1 clockwise seen from above: front-left and rear-right CW

rotor_thrust_coefficient: 2.3094e-6  # N/(rad/s)^2; chosen with rotor_speed_max_radps so that max T/W = 3 (Table I)
rotor_torque_coefficient: 3.7e-8     # N m/(rad/s)^2; estimate, torque/thrust ratio 0.016 m, typical for 6" props
rotor_inertia_kgm2: 5.0e-6           # kg m^2, propeller + motor bell about the spin axis; estimate (~3 g, 15 cm prop)
rotor_time_constant_s: 0.02          # s, first-order motor response; estimate, close to the Bebop actuator model
                                     #   of Smeur et al. 2016 (alpha ~ 0.1 per 512 Hz sample)
rotor_speed_min_radps: 300.0         # rad/s (~2900 rpm) in-flight idle, thrust 0.19 W; estimate
rotor_speed_max_radps: 1200.0        # rad/s (~11500 rpm); estimate; with rotor_thrust_coefficient gives
                                     #   max T/W = 3 (Table I) and hover at 693 rad/s

drag_coefficient_kgps: 0.57         # kg/s, linear drag F_A = Cd V against the velocity, Table I (C_D)
max_tilt_deg: 70.0                  # deg, Table I (max abs. roll and pitch angles)
max_roll_pitch_rate_degps: 360.0    # deg/s, Table I
max_yaw_rate_degps: 180.0           # deg/s, Table I
gravity_mps2: 9.81                  # m/s^2, standard value Table I's model uses (W = m g)
