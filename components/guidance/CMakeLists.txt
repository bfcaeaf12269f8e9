# The guidance algorithms (seed Part I section III, Part III 4.2): Eigen and the standard
# library only, no DDS. The node links this library.
add_library(swiftlet_guidance STATIC
  bangbang.cpp
  controller.cpp
  lateral.cpp
  pid.cpp
  switching.cpp
  types.cpp
)
target_link_libraries(swiftlet_guidance PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# Waypoint sequencing and flightplan files (yaml-cpp), shared by the node and the launcher.
add_library(swiftlet_mission STATIC mission.cpp flightplan_file.cpp)
target_link_libraries(swiftlet_mission PUBLIC swiftlet_params Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

add_executable(swiftlet_guidance_node guidance_node.cpp)
set_target_properties(swiftlet_guidance_node PROPERTIES OUTPUT_NAME swiftlet_guidance)
target_link_libraries(swiftlet_guidance_node PRIVATE swiftlet_guidance swiftlet_mission swiftlet_common swiftlet_warnings)
