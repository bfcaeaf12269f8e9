# The recording format (SQLite), shared by the recorder, export and report.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)  # GLOBAL: tests read recordings directly
add_library(swiftlet_recording STATIC recording.cpp)
target_link_libraries(swiftlet_recording PUBLIC swiftlet_root_include PRIVATE PkgConfig::SQLITE3 swiftlet_warnings)

add_executable(swiftlet_recorder_node recorder_node.cpp)
set_target_properties(swiftlet_recorder_node PROPERTIES OUTPUT_NAME swiftlet_recorder)
target_link_libraries(swiftlet_recorder_node PRIVATE swiftlet_recording swiftlet_common swiftlet_warnings)
