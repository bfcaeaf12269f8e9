# The time-optimal reference against closed forms: the bang-bang without drag, the guidance's
# switching solution with drag, mesh refinement, and the statuses of bad problems.
swiftlet_gtest(test_optimal
  SOURCES test_optimal.cpp
  LIBS swiftlet_optimal)
