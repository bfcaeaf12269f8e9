# INDI attitude loop as a library: Eigen and the standard library only.
add_library(swiftlet_attitude STATIC
  attitude_error.cpp
  indi_controller.cpp)
target_link_libraries(swiftlet_attitude PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# node executable: added by the runtime owner
add_executable(swiftlet_attitude_node attitude_node.cpp)
set_target_properties(swiftlet_attitude_node PROPERTIES OUTPUT_NAME swiftlet_attitude)
target_link_libraries(swiftlet_attitude_node PRIVATE swiftlet_attitude swiftlet_sim swiftlet_common swiftlet_warnings)
