# The guidance algorithms (thesis Part I section III, Part III 4.2): Eigen and the standard
# library only, no DDS. The node links this library.
add_library(swiftlet_guidance STATIC
  bangbang.cpp
  controller.cpp
  lateral.cpp
  pid.cpp
  switching.cpp
  types.cpp
)
target_link_libraries(swiftlet_guidance PUBLIC swiftlet_vehicle Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# Waypoint sequencing, the flightplan rules and flightplan files (yaml-cpp), shared by the node,
# the launcher and `swiftlet mission`.
add_library(swiftlet_mission STATIC mission.cpp flightplan_check.cpp flightplan_file.cpp)
target_link_libraries(swiftlet_mission PUBLIC swiftlet_params Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# The node's decisions around the controller (components/guidance/supervisor.hpp): no DDS.
add_library(swiftlet_guidance_supervisor STATIC supervisor.cpp plan_limits.cpp)
target_link_libraries(swiftlet_guidance_supervisor PUBLIC swiftlet_guidance swiftlet_mission PRIVATE swiftlet_warnings)

# The node's start-up work on its parameters (vehicle model, PID tuning, transition fit): the
# node and `launch --inproc` share it. Paths and logging format from swiftlet_common; no DDS.
add_library(swiftlet_guidance_setup STATIC guidance_setup.cpp)
target_link_libraries(swiftlet_guidance_setup PUBLIC swiftlet_guidance_supervisor swiftlet_vehicle PRIVATE swiftlet_common
  swiftlet_warnings)

swiftlet_component(guidance TARGET swiftlet_guidance_node SOURCES guidance_node.cpp LIBS swiftlet_guidance_setup)
