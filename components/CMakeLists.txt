add_subdirectory(attitude)
add_subdirectory(guidance)
