# The vehicle description and every component's model built from it.
swiftlet_gtest(test_vehicle SOURCES test_vehicle.cpp
  LIBS swiftlet_sim swiftlet_estimator swiftlet_guidance swiftlet_attitude swiftlet_params)
target_compile_definitions(test_vehicle PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")
