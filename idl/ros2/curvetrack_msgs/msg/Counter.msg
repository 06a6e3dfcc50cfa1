# Counter, a part of idl/Diagnostics.idl (tests/idl/ros2_interfaces.py checks it).

string name  # e.g. "rejected_samples", "stale_state", "clipped_commands"
int64 value  # monotone count since the service started
