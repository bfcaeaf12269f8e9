# Parrot Bebop-like quadcopter for the plant (swiftlet::sim::VehicleParams).
# Units are in the key names or the comments; "seed Table I" is the thesis' simulation table
# (shared/seed/000_7635175c280dbc1e.txt). "estimate" marks a physically plausible value for a
# ~0.45 kg, ~33 cm Bebop-class vehicle that has not been identified on a real airframe.
# Rotor layout and spin directions: see sim/vehicle_params.hpp.

mass_kg: 0.452                      # kg, seed Table I
inertia_kgm2: [1.8e-3, 1.9e-3, 3.3e-3]  # kg m^2 [Ixx, Iyy, Izz] FRD; estimate, Bebop-class order of magnitude
arm_length_m: 0.12                  # m, centre of mass to rotor axis, square X layout; estimate

rotor_thrust_coefficient: 2.3094e-6  # N/(rad/s)^2; chosen with rotor_speed_max_radps so that max T/W = 3 (seed Table I)
rotor_torque_coefficient: 3.7e-8     # N m/(rad/s)^2; estimate, torque/thrust ratio 0.016 m, typical for 6" props
rotor_inertia_kgm2: 5.0e-6           # kg m^2, propeller + motor bell about the spin axis; estimate (~3 g, 15 cm prop)
rotor_time_constant_s: 0.02          # s, first-order motor response; estimate, close to the Bebop actuator model
                                     #   of Smeur et al. 2016 (alpha ~ 0.1 per 512 Hz sample)
rotor_speed_min_radps: 300.0         # rad/s (~2900 rpm) in-flight idle, thrust 0.19 W; estimate
rotor_speed_max_radps: 1200.0        # rad/s (~11500 rpm); estimate; with rotor_thrust_coefficient gives
                                     #   max T/W = 3 (seed Table I) and hover at 693 rad/s

drag_coefficient_kgps: 0.57         # kg/s, linear drag F_A = Cd V against the velocity, seed Table I (C_D)
max_tilt_deg: 70.0                  # deg, seed Table I (max abs. roll and pitch angles)
max_roll_pitch_rate_degps: 360.0    # deg/s, seed Table I
max_yaw_rate_degps: 180.0           # deg/s, seed Table I
gravity_mps2: 9.81                  # m/s^2, standard value the seed uses (W = m g)
