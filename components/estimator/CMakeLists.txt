# State estimator as a library: Eigen and the standard library only.
add_library(swiftlet_estimator STATIC
  attitude_filter.cpp
  complementary_filter.cpp
  mocap_gate.cpp
  outage_monitor.cpp
  state_estimator.cpp)
target_link_libraries(swiftlet_estimator PUBLIC swiftlet_vehicle Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

swiftlet_component(estimator TARGET swiftlet_estimator_node SOURCES estimator_node.cpp LIBS swiftlet_estimator swiftlet_vehicle)
