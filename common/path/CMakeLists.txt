# The reference path (docs/algorithm.md section 2): B-spline, arc length, geodesy, path files, VTP (and the progress-adaptive target), feasibility.
curvetrack_add_library(curvetrack_path
  SOURCES bspline.cpp path.cpp geodesy.cpp feasibility.cpp path_file.cpp vtp.cpp progress_target.cpp
  DEPS curvetrack_core Eigen3::Eigen yaml-cpp)

# The path of a mission/path message (idl/Path.idl), apart so the path library stays free of the IDL types.
curvetrack_add_library(curvetrack_path_message SOURCES path_message.cpp DEPS curvetrack_path curvetrack_msgs)
