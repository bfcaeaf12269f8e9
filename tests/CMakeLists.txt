# Unit tests: one folder per library they test. Integration tests start real processes.
#
# SWIFTLET_RANDOM_COUNT (environment) sets the case count of seeded randomized suites.

# Flights in tests leave out the time-optimal references of their metrics (docs/optimal.md): on
# a fresh machine the first solve of each leg geometry and vehicle costs seconds (the plant model
# up to minutes), which over the suite's flights adds many minutes. The gap has tests of its own
# (label optimal), which keep it. A test suite that flies passes FLIES to swiftlet_gtest; a
# folder of flight tests calls swiftlet_flights_without_gap() at its end.
set(swiftlet_no_gap SWIFTLET_OPTIMAL_GAP=off)
function(swiftlet_gtest name)
  cmake_parse_arguments(A "FLIES" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main swiftlet_warnings swiftlet_root_include)
  if(A_FLIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT ${swiftlet_no_gap})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  endif()
endfunction()
function(swiftlet_flights_without_gap)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t ${tests})
    get_property(labels TEST ${t} PROPERTY LABELS)
    if(NOT "optimal" IN_LIST labels)
      set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT ${swiftlet_no_gap})
    endif()
  endforeach()
endfunction()

# DDS domains for test flights. Domains 101-214 put their UDP ports into Linux's ephemeral
# range (the launcher warns), where any socket may take a discovery port, so tests use 1-100
# and 215-232. Domains 1-18 are a pool: swiftlet_pool_domain gives each caller the next one in
# turn, and swiftlet_domain_lock makes a test hold its domain as a RESOURCE_LOCK, so that tests
# sharing a pool domain never run at the same time. The other tests name fixed domains 19-100 and
# 215-232 (each file says which).
set_property(GLOBAL PROPERTY swiftlet_pool_next 0)
function(swiftlet_pool_domain out_var)
  get_property(n GLOBAL PROPERTY swiftlet_pool_next)
  math(EXPR domain "${n} % 18 + 1")
  math(EXPR n "${n} + 1")
  set_property(GLOBAL PROPERTY swiftlet_pool_next ${n})
  set(${out_var} ${domain} PARENT_SCOPE)
endfunction()
function(swiftlet_domain_lock test domain)
  set_property(TEST ${test} APPEND PROPERTY RESOURCE_LOCK dds_domain_${domain})
endfunction()

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(vehicle)
add_subdirectory(attitude)
add_subdirectory(guidance)
add_subdirectory(launch)
add_subdirectory(integration)
add_subdirectory(mocap)
add_subdirectory(natnet)
add_subdirectory(estimator)
add_subdirectory(report)
add_subdirectory(mcap)
add_subdirectory(optimal)
add_subdirectory(schema)
add_subdirectory(keys)

# ./swiftlet's install step against stand-ins for dpkg-query, apt-get, apt-cache, id and sudo.
add_test(NAME install.stand_ins COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_SOURCE_DIR}/swiftlet)
set_tests_properties(install.stand_ins PROPERTIES LABELS unit TIMEOUT 60)

# ./swiftlet coverage's per-folder table from a gcovr summary with known counts.
add_test(NAME coverage.folders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/coverage/test_folders.sh
         ${CMAKE_CURRENT_SOURCE_DIR}/coverage/folders.py)
set_tests_properties(coverage.folders PROPERTIES LABELS unit TIMEOUT 60)
