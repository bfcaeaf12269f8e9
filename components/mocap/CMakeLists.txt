# Optitrack-like mocap source as a library: Eigen and the standard library only. Its node also
# serves it as a mock Motive server over NatNet (output: natnet).
add_library(swiftlet_mocap STATIC
  mocap_params.cpp
  mocap_source.cpp
  motive_frame.cpp)
target_link_libraries(swiftlet_mocap PUBLIC Eigen3::Eigen swiftlet_natnet swiftlet_root_include PRIVATE swiftlet_warnings)

swiftlet_component(mocap TARGET swiftlet_mocap_node SOURCES mocap_node.cpp LIBS swiftlet_mocap swiftlet_natnet_udp)
