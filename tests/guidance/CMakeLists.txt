swiftlet_gtest(test_guidance
  SOURCES test_prediction.cpp test_switching.cpp test_lateral.cpp test_controller.cpp
  LIBS swiftlet_guidance)
