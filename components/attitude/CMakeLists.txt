# INDI attitude loop as a library: Eigen and the standard library only.
add_library(swiftlet_attitude STATIC
  attitude_error.cpp
  indi_controller.cpp)
target_link_libraries(swiftlet_attitude PUBLIC swiftlet_vehicle Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

swiftlet_component(attitude TARGET swiftlet_attitude_node SOURCES attitude_node.cpp LIBS swiftlet_attitude swiftlet_vehicle)
