# /clock — sim time, published by the sim in lockstep or realtime mode (rosgraph_msgs/Clock shape).
# QoS: reliable, keep_last 1.
# Field for field idl/Clock.idl (tests/idl/ros2_interfaces.py checks it).

builtin_interfaces/Time clock  # current sim time
