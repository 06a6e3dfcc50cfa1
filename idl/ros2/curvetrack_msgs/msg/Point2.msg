# Point2, a part of idl/Path.idl (tests/idl/ros2_interfaces.py checks it).

float64 x  # east [m], local ENU frame
float64 y  # north [m], local ENU frame
