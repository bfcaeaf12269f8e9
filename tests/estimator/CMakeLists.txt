swiftlet_gtest(test_estimator
  SOURCES test_flight.cpp test_rejection.cpp test_outage.cpp test_complementary.cpp
  LIBS swiftlet_sim_harness swiftlet_params)

# The mocap gate alone, at the boundary of every rejection reason.
swiftlet_gtest(test_estimator_gate
  SOURCES test_mocap_gate_boundaries.cpp
  LIBS swiftlet_estimator)
