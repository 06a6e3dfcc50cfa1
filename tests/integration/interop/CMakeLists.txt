# Other participants on the domain, over real processes: hostile samples (malformed fields) that
# a service must survive and count; a foreign Fast DDS application and Fast DDS' Discovery Server,
# which must survive what our participants announce.

# The foreign participant's own type, generated as a user's application would (with TypeObjects).
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(foreign_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/foreign)
set(foreign_sources ${foreign_gen_dir}/Greeting.cxx ${foreign_gen_dir}/GreetingPubSubTypes.cxx ${foreign_gen_dir}/GreetingTypeObject.cxx)
add_custom_command(
  OUTPUT ${foreign_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${foreign_gen_dir}
  COMMAND ${FASTDDSGEN} -typeobject -replace -d ${foreign_gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}/Greeting.idl > ${foreign_gen_dir}.log
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Greeting.idl
  COMMENT "fastddsgen: generating the foreign participant's type"
  VERBATIM)
add_executable(curvetrack-foreign-participant foreign_participant.cpp ${foreign_sources})
target_include_directories(curvetrack-foreign-participant SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(${foreign_sources} PROPERTIES COMPILE_OPTIONS -w)
target_link_libraries(curvetrack-foreign-participant PRIVATE fastrtps fastcdr)

curvetrack_add_gtest(test_integration_interop
  SOURCES test_hostile_samples.cpp test_foreign_participants.cpp test_cyclone.cpp
  DEPS curvetrack_dds curvetrack_mcap curvetrack_test_process
  LABELS integration
  TIMEOUT 600)
add_dependencies(test_integration_interop curvetrack-dds-probe curvetrack-controller curvetrack-planner curvetrack-topic
                 curvetrack-foreign-participant curvetrack-estimator curvetrack-learner curvetrack-sim curvetrack-recorder)

# Cyclone DDS (Debian cyclonedds-dev, cyclonedds-tools; bootstrap installs them): a C participant
# of another vendor that uses our topics under the ROS 2 type names (test_cyclone.cpp).
find_package(CycloneDDS CONFIG QUIET)
if(CycloneDDS_FOUND)
  enable_language(C)
  idlc_generate(TARGET curvetrack_cyclone_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/CycloneTypes.idl)
  add_executable(curvetrack-cyclone-peer cyclone_peer.c)
  target_link_libraries(curvetrack-cyclone-peer PRIVATE curvetrack_cyclone_types CycloneDDS::ddsc)
  add_dependencies(test_integration_interop curvetrack-cyclone-peer)
else()
  message(STATUS "Cyclone DDS not found: the Cyclone interop test skips (deploy/bootstrap.sh installs it)")
endif()
