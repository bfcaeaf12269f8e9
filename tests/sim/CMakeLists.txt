swiftlet_gtest(test_sim
  SOURCES test_vehicle_params.cpp test_plant.cpp test_imu.cpp
  LIBS swiftlet_sim swiftlet_params)
target_compile_definitions(test_sim PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")
