# Plant library: rigid body, rotors, drag, ground, IMU. Eigen and the standard library only.
add_library(swiftlet_sim STATIC
  vehicle_params.cpp
  plant.cpp
  imu.cpp)
target_link_libraries(swiftlet_sim PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# node executable: added by the runtime owner
add_executable(swiftlet_plant plant_node.cpp)
target_link_libraries(swiftlet_plant PRIVATE swiftlet_sim swiftlet_common swiftlet_warnings)
