# NatNet (Optitrack Motive's streaming protocol) as libraries: the packet parser and writer, the
# Optitrack axes, the parameters (Eigen and the standard library only), and apart from them the
# UDP sockets (POSIX).
add_library(swiftlet_natnet STATIC
  natnet_packet.cpp
  natnet_writer.cpp
  natnet_params.cpp
  natnet_ingest.cpp
  optitrack_frame.cpp)
target_link_libraries(swiftlet_natnet PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

add_library(swiftlet_natnet_udp STATIC natnet_udp.cpp)
target_link_libraries(swiftlet_natnet_udp PUBLIC swiftlet_natnet PRIVATE swiftlet_warnings)

swiftlet_component(natnet TARGET swiftlet_natnet_node SOURCES natnet_node.cpp LIBS swiftlet_natnet_udp)
