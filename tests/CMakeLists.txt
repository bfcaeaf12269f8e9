# Unit tests: one folder per library they test. Integration tests start real processes.
#
# SWIFTLET_RANDOM_COUNT (environment) sets the case count of seeded randomized suites.

function(swiftlet_gtest name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main swiftlet_warnings swiftlet_root_include)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(vehicle)
add_subdirectory(attitude)
add_subdirectory(guidance)
add_subdirectory(integration)
add_subdirectory(mocap)
add_subdirectory(estimator)
add_subdirectory(report)
add_subdirectory(mcap)
add_subdirectory(schema)

# ./swiftlet's install step against stand-ins for dpkg-query, apt-get, apt-cache, id and sudo.
add_test(NAME install.stand_ins COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_SOURCE_DIR}/swiftlet)
set_tests_properties(install.stand_ins PROPERTIES LABELS unit TIMEOUT 60)
