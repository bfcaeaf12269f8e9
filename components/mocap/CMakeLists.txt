# Optitrack-like mocap source as a library: Eigen and the standard library only.
add_library(swiftlet_mocap STATIC
  optitrack_frame.cpp
  mocap_params.cpp
  mocap_source.cpp)
target_link_libraries(swiftlet_mocap PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

add_executable(swiftlet_mocap_node mocap_node.cpp)
set_target_properties(swiftlet_mocap_node PROPERTIES OUTPUT_NAME swiftlet_mocap)
target_link_libraries(swiftlet_mocap_node PRIVATE swiftlet_mocap swiftlet_common swiftlet_warnings)
