# The vehicle description every component takes its model from. Eigen and the standard library
# only; vehicle_file.hpp (header only) loads it with common/params.hpp.
add_library(swiftlet_vehicle STATIC vehicle.cpp)
target_link_libraries(swiftlet_vehicle PUBLIC Eigen3::Eigen swiftlet_root_include PRIVATE swiftlet_warnings)
