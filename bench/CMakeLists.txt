# Google Benchmark micro-benchmarks; ./swiftlet bench builds them in Release and runs them.
function(swiftlet_benchmark name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} benchmark::benchmark benchmark::benchmark_main swiftlet_warnings
    swiftlet_root_include)
endfunction()
swiftlet_benchmark(bench_guidance SOURCES bench_guidance.cpp LIBS swiftlet_guidance)
swiftlet_benchmark(bench_plant_indi SOURCES bench_plant_indi.cpp LIBS swiftlet_sim swiftlet_attitude)
swiftlet_benchmark(bench_estimator SOURCES bench_estimator.cpp LIBS swiftlet_estimator)
