# /NS/diagnostics — one service's health: state, heartbeat and counters.
# QoS: reliable, keep_last 10.
# Field for field idl/Diagnostics.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header
string service          # executable kind: "sim", "controller", ...
string node             # fully qualified node name, e.g. "/uav1/controller"
uint8 level             # 0 OK, 1 WARN, 2 ERROR, 3 STALE
string message          # human-readable summary of the level
uint64 heartbeat        # increases by one per diagnostics message
Counter[] counters
