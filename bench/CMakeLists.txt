# Google Benchmark micro-benchmarks; ./swiftlet bench builds them in Release and runs them.
function(swiftlet_benchmark name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} benchmark::benchmark benchmark::benchmark_main swiftlet_warnings
    swiftlet_root_include)
endfunction()
swiftlet_benchmark(bench_guidance SOURCES bench_guidance.cpp LIBS swiftlet_guidance)
swiftlet_benchmark(bench_plant_indi SOURCES bench_plant_indi.cpp LIBS swiftlet_sim_harness)
swiftlet_benchmark(bench_estimator SOURCES bench_estimator.cpp LIBS swiftlet_estimator)

# bench/run helpers (./swiftlet bench): per-call tail timing, one DDS hop between two processes,
# and a reader for a run's recording (last Health per component, truth span).
add_executable(bench_p99 bench_p99.cpp)
target_link_libraries(bench_p99 PRIVATE swiftlet_guidance swiftlet_sim swiftlet_attitude swiftlet_estimator
  benchmark::benchmark nlohmann_json::nlohmann_json swiftlet_warnings swiftlet_root_include)
add_executable(dds_hop dds_hop.cpp)
target_link_libraries(dds_hop PRIVATE swiftlet_common nlohmann_json::nlohmann_json swiftlet_warnings swiftlet_root_include)
add_executable(recording_probe recording_probe.cpp)
target_link_libraries(recording_probe PRIVATE swiftlet_recording swiftlet_common nlohmann_json::nlohmann_json
  swiftlet_warnings swiftlet_root_include)
