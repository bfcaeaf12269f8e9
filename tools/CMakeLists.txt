# The swiftlet command line (build/bin/swiftlet) and the libraries behind its verbs.
add_library(swiftlet_tools STATIC attitude_steps.cpp)
target_link_libraries(swiftlet_tools PUBLIC swiftlet_params Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

add_executable(swiftlet_cli swiftlet_cli.cpp demo_command.cpp plan_command.cpp)
set_target_properties(swiftlet_cli PROPERTIES OUTPUT_NAME swiftlet)
target_link_libraries(swiftlet_cli PRIVATE swiftlet_tools swiftlet_common swiftlet_sim swiftlet_guidance swiftlet_warnings)
