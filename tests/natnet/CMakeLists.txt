swiftlet_gtest(test_natnet
  SOURCES test_optitrack_frame.cpp test_natnet_params.cpp
  LIBS swiftlet_natnet swiftlet_params)
