# Plant library: rigid body, rotors, drag, ground, IMU. Eigen and the standard library only.
add_library(swiftlet_sim STATIC
  plant.cpp
  imu.cpp)
target_link_libraries(swiftlet_sim PUBLIC swiftlet_vehicle Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)
