# Typed, validated service parameters: ROS 2 style YAML files, -p overrides, the shared command line.
curvetrack_add_library(curvetrack_config
  SOURCES value.cpp schema.cpp parameter_set.cpp params_file.cpp command_line.cpp
  DEPS curvetrack_core curvetrack_names curvetrack_log yaml-cpp)
