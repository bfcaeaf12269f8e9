# Parameters: header-only, yaml-cpp.
add_library(swiftlet_params INTERFACE)
target_link_libraries(swiftlet_params INTERFACE swiftlet_root_include yaml-cpp Eigen3::Eigen)

# The runtime every process links: DDS node, executor, health, logging, signals, component main.
add_library(swiftlet_common STATIC
  component.cpp
  dds_node.cpp
  dds_security.cpp
  domain_ports.cpp
  executor.cpp
  health.cpp
  lockstep.cpp
  logging.cpp
  paths.cpp
  process.cpp
  shm_segments.cpp
  signals.cpp
  tick_board.cpp
  topic_access.cpp)
target_link_libraries(swiftlet_common
  PUBLIC swiftlet_params swiftlet_msgs swiftlet_root_include spdlog::spdlog CLI11::CLI11 Eigen3::Eigen Threads::Threads
  PRIVATE swiftlet_warnings)
target_compile_definitions(swiftlet_common PRIVATE SWIFTLET_DEPLOY_DIR="${SWIFTLET_DEPLOY_DIR}")

# syscall() with a cached SYS_gettid (gettid_cache.hpp says why). An object library, so that
# every executable linking swiftlet_common carries the definition (an archive member would be
# left out, as nothing of ours calls it), exported for libfastrtps.so to bind to.
add_library(swiftlet_gettid_cache OBJECT gettid_cache.cpp)
target_link_libraries(swiftlet_gettid_cache PRIVATE swiftlet_root_include swiftlet_warnings ${CMAKE_DL_LIBS})
target_link_libraries(swiftlet_common INTERFACE $<TARGET_OBJECTS:swiftlet_gettid_cache> ${CMAKE_DL_LIBS})
target_link_options(swiftlet_common INTERFACE "LINKER:--export-dynamic-symbol=syscall")
