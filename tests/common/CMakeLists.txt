swiftlet_gtest(test_common
  SOURCES test_params.cpp test_loop_stats.cpp test_dds_node.cpp test_executor.cpp test_lockstep.cpp test_tick_board.cpp test_domain_ports.cpp test_message_types.cpp test_shm_segments.cpp test_gettid_cache.cpp
  LIBS swiftlet_common)
