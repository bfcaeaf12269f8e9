swiftlet_gtest(test_attitude
  SOURCES test_lowpass2.cpp test_attitude_error.cpp test_indi_params.cpp test_indi_closed_loop.cpp test_indi_resolve.cpp
  LIBS swiftlet_sim_harness swiftlet_params)

# The stale-setpoint failsafe: the thrust law alone, then flown on the plant to touchdown.
swiftlet_gtest(test_attitude_failsafe
  SOURCES test_failsafe.cpp
  LIBS swiftlet_sim_harness)
