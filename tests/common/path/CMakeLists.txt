curvetrack_add_gtest(test_path
  SOURCES test_bspline.cpp test_path.cpp test_geodesy.cpp test_feasibility.cpp test_path_file.cpp test_vtp.cpp test_progress_target.cpp test_no_allocation.cpp
  DEPS curvetrack_path)
