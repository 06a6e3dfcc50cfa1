# curvetrack-offline: one process, no DDS — episodes, training and evaluation on the kinematic model.
# The commands live in a library so tests run them in-process (main.cpp only forwards argv).
add_library(curvetrack_offline_commands STATIC offline_commands.cpp)
target_include_directories(curvetrack_offline_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(curvetrack_offline_commands PUBLIC curvetrack_learning curvetrack_control curvetrack_model curvetrack_path curvetrack_log)
curvetrack_add_executable(curvetrack-offline SOURCES main.cpp DEPS curvetrack_offline_commands)
