# State estimator as a library: Eigen and the standard library only.
add_library(swiftlet_estimator STATIC
  attitude_filter.cpp
  complementary_filter.cpp
  mocap_gate.cpp
  outage_monitor.cpp
  state_estimator.cpp)
target_link_libraries(swiftlet_estimator PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

add_executable(swiftlet_estimator_node estimator_node.cpp)
set_target_properties(swiftlet_estimator_node PROPERTIES OUTPUT_NAME swiftlet_estimator)
target_link_libraries(swiftlet_estimator_node PRIVATE swiftlet_estimator swiftlet_sim swiftlet_common swiftlet_warnings)
