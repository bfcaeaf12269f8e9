# Parameters: header-only, yaml-cpp.
add_library(swiftlet_params INTERFACE)
target_link_libraries(swiftlet_params INTERFACE swiftlet_root_include yaml-cpp Eigen3::Eigen)

# The runtime every process links: DDS node, executor, health, logging, signals, component main.
add_library(swiftlet_common STATIC
  component.cpp
  dds_node.cpp
  domain_ports.cpp
  executor.cpp
  health.cpp
  lockstep.cpp
  logging.cpp
  paths.cpp
  process.cpp
  shm_segments.cpp
  signals.cpp)
target_link_libraries(swiftlet_common
  PUBLIC swiftlet_params swiftlet_msgs swiftlet_root_include spdlog::spdlog CLI11::CLI11 Eigen3::Eigen Threads::Threads
  PRIVATE swiftlet_warnings)
target_compile_definitions(swiftlet_common PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")
