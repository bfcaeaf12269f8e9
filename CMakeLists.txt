cmake_minimum_required(VERSION 3.22)
project(swiftlet VERSION 0.1.0 LANGUAGES CXX)

option(SWIFTLET_TESTS "Build the unit and integration tests" ON)
option(SWIFTLET_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(SWIFTLET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWIFTLET_SANITIZE_THREAD "Build with ThreadSanitizer (./swiftlet sanitize thread)" OFF)
option(SWIFTLET_COVERAGE "Build with gcov line coverage (./swiftlet coverage)" OFF)
option(SWIFTLET_WERROR "Treat compiler warnings as errors (on in CI)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)

if(SWIFTLET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SWIFTLET_SANITIZE_THREAD)
  if(SWIFTLET_SANITIZE)
    message(FATAL_ERROR "SWIFTLET_SANITIZE and SWIFTLET_SANITIZE_THREAD exclude each other: use two build trees")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(SWIFTLET_COVERAGE)
  if(SWIFTLET_SANITIZE OR SWIFTLET_SANITIZE_THREAD)
    message(FATAL_ERROR "SWIFTLET_COVERAGE and the sanitizers exclude each other: use two build trees")
  endif()
  # -O1: -O2 folds lines into each other and the counts stop matching the source; -O0 makes the
  # lockstep and real-time flights of the suite too slow for their margins. Atomic counters:
  # the components count from several threads.
  add_compile_options(--coverage -O1 -fprofile-update=atomic)
  add_link_options(--coverage)
endif()

# Warnings apply to our own targets only; generated IDL code is built without them.
add_library(swiftlet_warnings INTERFACE)
target_compile_options(swiftlet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
  $<$<BOOL:${SWIFTLET_WERROR}>:-Werror>)

# Every target includes headers by their path from the repository root: "sim/plant.hpp".
add_library(swiftlet_root_include INTERFACE)
target_include_directories(swiftlet_root_include INTERFACE ${CMAKE_SOURCE_DIR})

# The default location of deploy/ (QoS XML, vehicle and parameter files) baked into binaries.
set(SWIFTLET_DEPLOY_DIR ${CMAKE_SOURCE_DIR}/deploy)

if(SWIFTLET_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(SWIFTLET_BENCH)
  find_package(benchmark REQUIRED)
endif()

# A component: its node as a library with its entry point <name>_main (components/entries.hpp),
# and an executable swiftlet_<name> that calls it. The launcher links the libraries too, so that
# `swiftlet launch --compose` runs components on threads of one process.
function(swiftlet_component name)
  cmake_parse_arguments(A "" "TARGET" "SOURCES;LIBS" ${ARGN})
  add_library(swiftlet_${name}_entry STATIC ${A_SOURCES})
  target_link_libraries(swiftlet_${name}_entry PUBLIC ${A_LIBS} swiftlet_common PRIVATE swiftlet_warnings)
  add_executable(${A_TARGET} ${CMAKE_SOURCE_DIR}/components/main.cpp)
  set_target_properties(${A_TARGET} PROPERTIES OUTPUT_NAME swiftlet_${name})
  target_compile_definitions(${A_TARGET} PRIVATE SWIFTLET_COMPONENT_ENTRY=${name}_main)
  target_link_libraries(${A_TARGET} PRIVATE swiftlet_${name}_entry swiftlet_warnings)
endfunction()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(vehicle)
add_subdirectory(sim)
add_subdirectory(components)
add_subdirectory(tools)
if(SWIFTLET_TESTS)
  add_subdirectory(tests)
endif()
if(SWIFTLET_BENCH)
  add_subdirectory(bench)
endif()
