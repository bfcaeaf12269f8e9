swiftlet_gtest(test_mocap
  SOURCES test_mocap_source.cpp test_motive_frame.cpp
  LIBS swiftlet_mocap swiftlet_params)
