swiftlet_gtest(test_natnet
  SOURCES test_optitrack_frame.cpp test_natnet_packet.cpp test_natnet_params.cpp test_natnet_ingest.cpp
  LIBS swiftlet_natnet swiftlet_params)

# The fuzz loop again, in an executable of its own built with AddressSanitizer and
# UndefinedBehaviorSanitizer from the parser's sources, so that the normal build runs it
# sanitized too (the libraries themselves are sanitized only with SWIFTLET_SANITIZE); the
# ingest's sources with them, as the loop feeds it every case.
# Not in a ThreadSanitizer build, whose -fsanitize=thread excludes ASan in one object.
if(NOT SWIFTLET_SANITIZE_THREAD)
  add_executable(natnet_fuzz_sanitized natnet_fuzz_main.cpp
    ${CMAKE_SOURCE_DIR}/components/natnet/natnet_packet.cpp
    ${CMAKE_SOURCE_DIR}/components/natnet/natnet_writer.cpp
    ${CMAKE_SOURCE_DIR}/components/natnet/natnet_ingest.cpp
    ${CMAKE_SOURCE_DIR}/components/natnet/optitrack_frame.cpp)
  target_link_libraries(natnet_fuzz_sanitized PRIVATE Eigen3::Eigen swiftlet_warnings swiftlet_root_include)
  target_compile_options(natnet_fuzz_sanitized PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(natnet_fuzz_sanitized PRIVATE -fsanitize=address,undefined)
  add_test(NAME natnet.fuzz_asan_ubsan COMMAND natnet_fuzz_sanitized)
  set_tests_properties(natnet.fuzz_asan_ubsan PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# The UDP sockets on loopback, on ports the kernel picks (no fixed port, no DDS).
swiftlet_gtest(test_natnet_udp SOURCES test_natnet_udp.cpp LIBS swiftlet_natnet_udp)
