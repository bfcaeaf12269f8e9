swiftlet_gtest(test_mocap
  SOURCES test_mocap_source.cpp
  LIBS swiftlet_mocap swiftlet_params)
