# Topic types. fastddsgen generates the C++ into the build tree at build time; nothing generated
# is committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(SWIFTLET_IDL_TYPES
  GroundTruth ImuSample MocapPose StateEstimate AttitudeSetpoint GuidanceStatus MotorCommand
  Flightplan Health Clock Param)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/swiftlet/msg)
set(gen_sources)
foreach(type ${SWIFTLET_IDL_TYPES})
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/swiftlet/${type}.idl)
  set(outputs ${gen_dir}/${type}.h ${gen_dir}/${type}.cxx ${gen_dir}/${type}PubSubTypes.h
    ${gen_dir}/${type}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} -replace -d ${gen_dir} ${idl} > /dev/null
    DEPENDS ${idl}
    COMMENT "fastddsgen ${type}.idl"
    VERBATIM)
  list(APPEND gen_sources ${gen_dir}/${type}.cxx ${gen_dir}/${type}PubSubTypes.cxx)
endforeach()

# One visit_fields() per struct (common/msg_fields.hpp), from the same IDL files.
set(idl_files)
foreach(type ${SWIFTLET_IDL_TYPES})
  list(APPEND idl_files ${CMAKE_CURRENT_SOURCE_DIR}/swiftlet/${type}.idl)
endforeach()
set(fields_header ${gen_dir}/msg_fields.hpp)
add_custom_command(
  OUTPUT ${fields_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${fields_header} "-DIDL_FILES=${idl_files}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/msg_fields.cmake
  DEPENDS ${idl_files} ${CMAKE_CURRENT_SOURCE_DIR}/msg_fields.cmake
  COMMENT "visit_fields from idl/swiftlet/*.idl"
  VERBATIM)

add_library(swiftlet_msgs STATIC ${gen_sources} ${fields_header})
# Generated headers include each other by bare name; users include "swiftlet/msg/Type.h".
target_include_directories(swiftlet_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated ${gen_dir})
target_link_libraries(swiftlet_msgs PUBLIC fastcdr fastrtps)
target_compile_options(swiftlet_msgs PRIVATE -w)
