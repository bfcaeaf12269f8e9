# Metrics, CSV export, comparison and the HTML report, on synthetic recordings.
swiftlet_gtest(test_report
  SOURCES test_metrics.cpp test_export.cpp test_compare.cpp test_build_report.cpp test_recording.cpp
  LIBS swiftlet_report PkgConfig::SQLITE3)
target_compile_definitions(test_report PRIVATE SWIFTLET_TEST_TMP="${CMAKE_BINARY_DIR}/test-runs/report")

# Known answers for handovers, topic loss and latency, end-to-end latency.
swiftlet_gtest(test_report_known_answers
  SOURCES test_metrics_known_answers.cpp
  LIBS swiftlet_report PkgConfig::SQLITE3)
target_compile_definitions(test_report_known_answers PRIVATE SWIFTLET_TEST_TMP="${CMAKE_BINARY_DIR}/test-runs/report")
