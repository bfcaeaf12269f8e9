# The launcher's run plan and run directory writer as units: nothing is started.
swiftlet_gtest(test_run_plan
  SOURCES test_run_plan.cpp
  LIBS swiftlet_launch)
swiftlet_gtest(test_secured_start
  SOURCES test_secured_start.cpp
  LIBS swiftlet_launch)
