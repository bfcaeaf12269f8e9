# The time-optimal reference (`swiftlet optimal`): trapezoidal collocation solved by IPOPT.
# Eigen, IPOPT and the standard library; no DDS.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(swiftlet_optimal STATIC solve.cpp flightplan_problems.cpp gap.cpp)
target_link_libraries(swiftlet_optimal PUBLIC swiftlet_guidance swiftlet_mission swiftlet_vehicle Eigen3::Eigen PkgConfig::IPOPT
  swiftlet_params nlohmann_json::nlohmann_json
  swiftlet_root_include PRIVATE swiftlet_warnings)
