# /NS/diagnostics — one service's health: state, heartbeat and counters.
# QoS: reliable, keep_last 10.
# Field for field idl/Diagnostics.idl (tests/idl/ros2_interfaces.py checks it).

uint8 LEVEL_OK=0
uint8 LEVEL_WARN=1
uint8 LEVEL_ERROR=2
uint8 LEVEL_STALE=3

std_msgs/Header header
string service          # executable kind: "sim", "controller", ...
string node             # fully qualified node name, e.g. "/uav1/controller"
uint8 level             # LEVEL_*
string message          # human-readable summary of the level
uint64 heartbeat        # increases by one per diagnostics message
Counter[] counters
