swiftlet_gtest(test_guidance
  SOURCES test_prediction.cpp test_switching.cpp test_lateral.cpp test_controller.cpp
  LIBS swiftlet_guidance swiftlet_params)
target_compile_definitions(test_guidance PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")

# Closed loop on the real plant, IMU and INDI (tools/sim_flight.hpp) and the transition-loss fit.
swiftlet_gtest(test_guidance_closed_loop
  SOURCES test_closed_loop.cpp test_transition_fit.cpp test_pid_tuning.cpp
  LIBS swiftlet_sim_flight)
target_compile_definitions(test_guidance_closed_loop PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")

# The bang-bang prediction against an independent RK4 integration of the thesis's model.
swiftlet_gtest(test_guidance_oracle
  SOURCES test_switching_oracle.cpp
  LIBS swiftlet_guidance)

# The node's supervision, the mission's waypoint logic and the flightplan rules as units (no DDS,
# exact answers).
swiftlet_gtest(test_guidance_supervisor
  SOURCES test_supervisor.cpp test_mission.cpp test_flightplan_check.cpp
  LIBS swiftlet_guidance_supervisor)
