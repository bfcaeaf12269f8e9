# The swiftlet command line (build/bin/swiftlet) and the libraries behind its verbs.


add_library(swiftlet_tools STATIC attitude_steps.cpp)
target_link_libraries(swiftlet_tools PUBLIC swiftlet_params Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)

# Metrics, plots and the HTML report of a recorded run.
add_library(swiftlet_report STATIC
  report/run_data.cpp
  report/metrics.cpp
  report/finish_run.cpp
  report/build_report.cpp
  report/csv_export.cpp
  report/compare.cpp)
target_link_libraries(swiftlet_report PUBLIC swiftlet_recording swiftlet_msgs swiftlet_optimal nlohmann_json::nlohmann_json Eigen3::Eigen
  swiftlet_root_include PRIVATE swiftlet_common swiftlet_warnings)

# Scenarios and the launcher.
add_library(swiftlet_launch STATIC
  launch/scenario.cpp
  launch/run_plan.cpp
  launch/flightplan_limits.cpp
  launch/run_supervisor.cpp
  launch/secured_start.cpp
  launch/run_directory.cpp
  launch/launcher.cpp
  launch/hosted_component.cpp
  launch/launch_command.cpp
  inproc/inproc_config.cpp
  inproc/inproc_flight.cpp
  inproc/inproc_launch.cpp
  inproc/inproc_recorder.cpp
  keys/security_documents.cpp
  keys/keystore.cpp)
target_link_libraries(swiftlet_launch PUBLIC swiftlet_common swiftlet_mission swiftlet_guidance_supervisor swiftlet_report CLI11::CLI11
  swiftlet_sim_harness swiftlet_guidance_setup swiftlet_recording
  swiftlet_plant_entry swiftlet_mocap_entry swiftlet_natnet_entry swiftlet_estimator_entry swiftlet_guidance_entry swiftlet_attitude_entry
  swiftlet_recorder_entry swiftlet_vehicle PRIVATE swiftlet_warnings)

# Sweeps: the plan of launches, running them side by side, jobs for other engines, the table.
add_library(swiftlet_sweep STATIC sweep/sweep_plan.cpp sweep/sweep_pool.cpp sweep/sweep_emit.cpp sweep/sweep_table.cpp)
target_link_libraries(swiftlet_sweep PUBLIC swiftlet_common swiftlet_report nlohmann_json::nlohmann_json swiftlet_root_include
  PRIVATE swiftlet_warnings)

# The in-process simulation harness (plant + IMU + INDI, with mocap and the estimator when asked
# for; no DDS), shared by the tools, the tests and the benchmarks.
add_library(swiftlet_sim_harness STATIC sim_harness.cpp)
target_link_libraries(swiftlet_sim_harness PUBLIC swiftlet_sim swiftlet_attitude swiftlet_estimator swiftlet_mocap
  swiftlet_root_include PRIVATE swiftlet_warnings)

# Guidance flown in the harness, the transition-loss fit and the PID tuning.
add_library(swiftlet_sim_flight STATIC sim_flight.cpp transition_samples.cpp transition_fit.cpp pid_tuning.cpp)
target_link_libraries(swiftlet_sim_flight PUBLIC swiftlet_sim_harness swiftlet_guidance swiftlet_mission swiftlet_params
  swiftlet_root_include PRIVATE swiftlet_warnings)

# Transition samples from a launcher's recording (`fit-transition RUN_DIR`).
add_library(swiftlet_recorded_transitions STATIC recorded_transitions.cpp)
target_link_libraries(swiftlet_recorded_transitions PUBLIC swiftlet_sim_flight swiftlet_report PRIVATE swiftlet_warnings)

add_subdirectory(optimal)

add_executable(swiftlet_cli swiftlet_cli.cpp demo_command.cpp plan_command.cpp fit_transition_command.cpp tune_pid_command.cpp
  report_command.cpp export_command.cpp compare_command.cpp sweep_command.cpp param_command.cpp ctl_command.cpp
  mission_command.cpp optimal_command.cpp keys_command.cpp keystore_option.cpp)
set_target_properties(swiftlet_cli PROPERTIES OUTPUT_NAME swiftlet)
target_link_libraries(swiftlet_cli PRIVATE swiftlet_tools swiftlet_launch swiftlet_sweep swiftlet_sim_flight swiftlet_recorded_transitions
  swiftlet_common swiftlet_sim swiftlet_guidance swiftlet_optimal swiftlet_mission nlohmann_json::nlohmann_json
  swiftlet_warnings)

# The topic tools: `swiftlet topic list|hz|delay|echo` on a running launch.
add_library(swiftlet_topic STATIC topic/topic_types.cpp topic/echo_yaml.cpp topic/qos_profile.cpp topic/monitor.cpp
  topic/topic_stats.cpp topic/topic_list.cpp)
target_link_libraries(swiftlet_topic PUBLIC swiftlet_common PRIVATE swiftlet_warnings)
target_sources(swiftlet_cli PRIVATE topic_command.cpp)
target_link_libraries(swiftlet_cli PRIVATE swiftlet_topic)

# MCAP export (`swiftlet export --mcap`, launch's record.mcap): the writer, the recording's
# topics as channels, and the IDL files embedded as the schemas (generated at build time).
file(GLOB swiftlet_idl_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/idl/swiftlet/*.idl)
set(swiftlet_idl_texts ${CMAKE_CURRENT_BINARY_DIR}/generated/idl_texts.cpp)
add_custom_command(OUTPUT ${swiftlet_idl_texts}
  COMMAND ${CMAKE_COMMAND} -DOUT=${swiftlet_idl_texts} "-DIDL_FILES=${swiftlet_idl_files}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/mcap/embed_idl.cmake
  DEPENDS ${swiftlet_idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/mcap/embed_idl.cmake
  COMMENT "embedding idl/swiftlet/*.idl for the MCAP schemas"
  VERBATIM)
add_library(swiftlet_mcap STATIC mcap/mcap_writer.cpp mcap/mcap_reader.cpp mcap/idl_texts.cpp mcap/mcap_export.cpp
  mcap/mcap_import.cpp ${swiftlet_idl_texts})
target_compile_definitions(swiftlet_mcap PRIVATE SWIFTLET_VERSION="${PROJECT_VERSION}")
target_link_libraries(swiftlet_mcap PUBLIC swiftlet_recording swiftlet_msgs swiftlet_root_include
  PRIVATE swiftlet_topic nlohmann_json::nlohmann_json PkgConfig::SQLITE3 swiftlet_warnings)
target_link_libraries(swiftlet_launch PRIVATE swiftlet_mcap)
target_sources(swiftlet_cli PRIVATE import_command.cpp)
target_link_libraries(swiftlet_cli PRIVATE swiftlet_mcap)
