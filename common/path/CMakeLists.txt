# The reference path (docs/algorithm.md section 2): B-spline, arc length, geodesy, path files, VTP (and the progress-adaptive target), feasibility.
curvetrack_add_library(curvetrack_path
  SOURCES bspline.cpp path.cpp geodesy.cpp feasibility.cpp path_file.cpp vtp.cpp progress_target.cpp
  DEPS curvetrack_core Eigen3::Eigen yaml-cpp)
