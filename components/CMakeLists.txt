add_subdirectory(attitude)
add_subdirectory(guidance)
add_subdirectory(mocap)
add_subdirectory(estimator)
