# /NS/control/command — what the controller asks the vehicle to fly. QoS: reliable, keep_last 10.
# Field for field idl/ControlCommand.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header               # stamp = time the command was computed
builtin_interfaces/Time state_stamp  # stamp of the state it was computed from (lockstep key)
float64 u_v                          # airspeed command [m/s]
float64 u_w                          # heading-rate command [rad/s]
string controller                    # "irl", "plos", "nlgl", "bs"; "safe" (stale state), "initializing"/"failed" (estimator not ready)
uint32 policy_version                # version of the IRL policy used (0 = initial)
uint32 episode                       # episode of the state it was computed for (lockstep key)
bool safe_mode                       # true: state stale, this is the documented safe command
