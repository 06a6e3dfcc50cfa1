# The vehicle model the learner trains on and the offline runner flies: kinematics (46).
curvetrack_add_library(curvetrack_model SOURCES kinematic_model.cpp DEPS curvetrack_core Eigen3::Eigen)
