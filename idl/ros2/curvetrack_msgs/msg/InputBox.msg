# InputBox, a part of idl/Path.idl (tests/idl/ros2_interfaces.py checks it).

float64 v_min  # lowest airspeed command (stall margin) [m/s]
float64 v_max  # highest airspeed command [m/s]
float64 w_max  # heading-rate command limit, symmetric: |u_w| <= w_max [rad/s]
