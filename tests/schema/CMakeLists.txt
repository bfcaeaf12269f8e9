# The message schema read from idl/swiftlet/*.idl against what `topic echo` prints and the CSV
# export writes; no DDS.
swiftlet_gtest(test_schema
  SOURCES test_schema.cpp
  LIBS swiftlet_report swiftlet_topic PkgConfig::SQLITE3)
target_compile_definitions(test_schema PRIVATE SWIFTLET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SWIFTLET_TEST_TMP="${CMAKE_BINARY_DIR}/test-runs/schema")
