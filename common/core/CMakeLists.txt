# Header-only vocabulary shared by every library: angles, the input box.
curvetrack_add_library(curvetrack_core DEPS Eigen3::Eigen)
