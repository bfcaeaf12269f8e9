# The time-optimal reference against closed forms: the bang-bang without drag, the guidance's
# switching solution with drag, mesh refinement, and the statuses of bad problems.
swiftlet_gtest(test_optimal
  SOURCES test_optimal.cpp test_gap.cpp
  LIBS swiftlet_optimal)

# The verb through the command line (no DDS).
add_test(NAME optimal.verb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verb.sh $<TARGET_FILE:swiftlet_cli> ${CMAKE_SOURCE_DIR}/deploy)
set_tests_properties(optimal.verb PROPERTIES LABELS "unit;optimal" TIMEOUT 300)
