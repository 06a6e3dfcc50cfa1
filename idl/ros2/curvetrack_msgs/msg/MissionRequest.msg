# /NS/mission/request — ask the mission planner for a new mission at runtime.
# QoS: reliable, keep_last 10. A refused request leaves the current path in place.
# Field for field idl/MissionRequest.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header
string frame            # "enu" (waypoints in metres) or "wgs84" (x = lat, y = lon, degrees)
bool closed             # closed path (first waypoint repeated last)
float64 v_d             # VTP speed [m/s]
InputBox box            # input constraints to validate the path against
Point2[] waypoints      # the control points
