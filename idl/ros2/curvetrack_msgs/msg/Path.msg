# /NS/mission/path — the reference path, published latched by the mission planner.
# QoS: reliable, transient_local, keep_last 1.
# The controller rebuilds the exact B-spline from control_points; samples are for tools.
# Field for field idl/Path.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header   # frame_id "enu"
uint32 path_id           # increases with every new mission
bool closed              # true: periodic cubic B-spline, VTP loops
float64 v_d              # VTP speed along the path [m/s]
float64 length           # total arc length [m]
float64 origin_lat       # WGS-84 latitude of the ENU origin [deg] (0 if frame was enu)
float64 origin_lon       # WGS-84 longitude of the ENU origin [deg]
InputBox box             # the vehicle's input constraints for this mission
Point2[] control_points  # B-spline control points (the waypoints) [m]
PathSample[] samples     # the path sampled at equal arc length, for tools
