# The topic contract: generate C++ types and PubSubTypes with fastddsgen at build time into the
# build tree (never committed), and embed the IDL text for MCAP schemas. No TypeObjects
# (-typeobject): what Fast DDS 2.9 propagates from them crashes other Fast DDS 2.9 participants
# and Cyclone DDS refuses it (docs/design/services.md, "Type information on the wire").
find_program(FASTDDSGEN fastddsgen REQUIRED)

file(GLOB CURVETRACK_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT CURVETRACK_IDL_FILES)
set(gen_dir ${CMAKE_BINARY_DIR}/generated/curvetrack_msgs)

set(gen_sources)
foreach(idl ${CURVETRACK_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  foreach(suffix ".cxx" "PubSubTypes.cxx")
    list(APPEND gen_sources ${gen_dir}/${stem}${suffix})
  endforeach()
endforeach()

add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir} ${gen_dir}.tmp
  # -cs: case-sensitive identifiers, so a member `header` may have type `Header` (as in ROS 2).
  # -t: fastddsgen preprocesses each file to <tmp>/<name>.idl.cc, by default in /tmp; two builds
  # generating at once (two build folders, two checkouts) would read each other's half-written
  # files and generate empty types.
  COMMAND ${FASTDDSGEN} -cs -replace -d ${gen_dir} -t ${gen_dir}.tmp -I ${CMAKE_CURRENT_SOURCE_DIR} ${CURVETRACK_IDL_FILES} > ${gen_dir}.log
  DEPENDS ${CURVETRACK_IDL_FILES}
  COMMENT "fastddsgen: generating the curvetrack_msgs types"
  VERBATIM)

set(idl_text_cpp ${CMAKE_BINARY_DIR}/generated/idl_text.cpp)
add_custom_command(
  OUTPUT ${idl_text_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${idl_text_cpp} -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedIdl.cmake
  DEPENDS ${CURVETRACK_IDL_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedIdl.cmake
  COMMENT "Embedding IDL text for MCAP schemas")

# The .msg text of the ROS 2 interface package and of the ROS 2 types it uses, for the recorder's
# ros2msg schemas (curvetrack_msgs/msg_text.hpp): generated from the files, never a second copy.
set(msg_dirs ${CMAKE_CURRENT_SOURCE_DIR}/ros2 ${CMAKE_CURRENT_SOURCE_DIR}/ros2/dependencies)
file(GLOB CURVETRACK_MSG_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2/curvetrack_msgs/msg/*.msg
     ${CMAKE_CURRENT_SOURCE_DIR}/ros2/dependencies/*/msg/*.msg)
set(msg_text_cpp ${CMAKE_BINARY_DIR}/generated/msg_text.cpp)
add_custom_command(
  OUTPUT ${msg_text_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${msg_text_cpp} "-DMSG_DIRS=${msg_dirs}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedMsg.cmake
  DEPENDS ${CURVETRACK_MSG_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedMsg.cmake
  COMMENT "Embedding .msg text for ros2msg MCAP schemas"
  VERBATIM)

add_library(curvetrack_msgs STATIC ${gen_sources} ${idl_text_cpp} ${msg_text_cpp} type_names.cpp msg_text.cpp)
# Generated code is not ours to fix: no warnings from it (type_names.cpp and msg_text.cpp are ours).
set_source_files_properties(${gen_sources} ${idl_text_cpp} ${msg_text_cpp} PROPERTIES COMPILE_OPTIONS -w)
# SYSTEM: warnings in the generated headers do not fail -Werror in the code that includes them.
target_include_directories(curvetrack_msgs SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_include_directories(curvetrack_msgs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(curvetrack_msgs PUBLIC fastrtps fastcdr)
