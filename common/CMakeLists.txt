# Parameters: header-only, yaml-cpp.
add_library(swiftlet_params INTERFACE)
target_link_libraries(swiftlet_params INTERFACE swiftlet_root_include yaml-cpp Eigen3::Eigen)
