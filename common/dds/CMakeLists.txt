# The DDS layer: the one place that uses Fast DDS' API (participant, typed pub/sub, QoS presets,
# XML profiles, shutdown). Services see only Node, Publisher<Msg>, Subscription<Msg>.
set(profile_cpp ${CMAKE_BINARY_DIR}/generated/builtin_profile.cpp)
add_custom_command(
  OUTPUT ${profile_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${profile_cpp} -DIN=${PROJECT_SOURCE_DIR}/deploy/profiles/localhost.xml
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedProfile.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/deploy/profiles/localhost.xml ${PROJECT_SOURCE_DIR}/cmake/EmbedProfile.cmake
  COMMENT "Embedding the localhost Fast DDS profile")

curvetrack_add_library(curvetrack_dds
  SOURCES endpoint.cpp graph.cpp guid_text.cpp message_types.cpp node.cpp profile.cpp qos.cpp raw_endpoint.cpp sample_rejections.cpp sample_rules.cpp
          security.cpp shutdown.cpp topics.cpp ${profile_cpp}
  DEPS curvetrack_msgs curvetrack_core curvetrack_names curvetrack_log curvetrack_time fastrtps OpenSSL::Crypto
       Threads::Threads)
