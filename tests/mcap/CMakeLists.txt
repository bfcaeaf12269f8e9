# MCAP export (tools/mcap): the writer's unit tests, and exported runs read by readers that are
# not swiftlet's (test_mcap.sh with check_mcap.mjs: @mcap/core and Foxglove's omgidl libraries,
# from tests/mcap/node_modules; skipped with the reason when node or those are missing).
swiftlet_gtest(test_mcap_writer SOURCES test_mcap_writer.cpp LIBS swiftlet_mcap)

# Lockstep launches with --compose, on domains 94-97 (tests/README.md).
function(swiftlet_mcap_test name)
  add_test(NAME mcap.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_mcap.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_BINARY_DIR}/test-runs/mcap-${name}
      ${name} ${ARGN})
  set_tests_properties(mcap.${name} PROPERTIES LABELS scenario TIMEOUT 300 SKIP_RETURN_CODE 77)
endfunction()
swiftlet_mcap_test(rectangle 94 95)
swiftlet_mcap_test(failover 96)
swiftlet_mcap_test(bad-input 97)

swiftlet_flights_without_gap()
