# Integration tests: real processes over DDS, each on its own domain id (tests/README.md).
swiftlet_gtest(test_processes SOURCES test_processes.cpp LIBS swiftlet_common)
target_compile_definitions(test_processes PRIVATE SWIFTLET_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(test_processes swiftlet_plant swiftlet_attitude_node)

# Plant + INDI attitude loop in real time: hover 5 s under 2 deg error, then a 20 deg pitch step.
add_test(NAME integration.plant_attitude.hover_pitch_step
  COMMAND swiftlet_cli demo --check --domain 230
    --sequence ${CMAKE_CURRENT_SOURCE_DIR}/hover_pitch.yaml
    --out ${CMAKE_BINARY_DIR}/test-runs/hover_pitch_step)
set_tests_properties(integration.plant_attitude.hover_pitch_step PROPERTIES LABELS integration TIMEOUT 120)
