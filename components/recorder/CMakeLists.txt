# The recording format (SQLite), shared by the recorder, export and report.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)  # GLOBAL: tests read recordings directly
add_library(swiftlet_recording STATIC recording.cpp)
target_link_libraries(swiftlet_recording PUBLIC swiftlet_root_include PRIVATE PkgConfig::SQLITE3 swiftlet_warnings)

swiftlet_component(recorder TARGET swiftlet_recorder_node SOURCES recorder_node.cpp LIBS swiftlet_recording)
