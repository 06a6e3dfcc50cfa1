# ROS 2 name rules (namespaces, node names, topic names) and the ROS 2 -> DDS topic mapping.
curvetrack_add_library(curvetrack_names SOURCES names.cpp)
