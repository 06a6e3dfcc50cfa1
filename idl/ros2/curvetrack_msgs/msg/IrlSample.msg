# /NS/learning/samples — one integral-reinforcement sample per interval T (controller -> learner).
# QoS: reliable, keep_last 1000.
# Field for field idl/IrlSample.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header  # stamp = t + T, the end of the interval
uint32 policy_version   # version of the policy that flew the interval (on-policy check)
uint32 episode          # training episode the interval belongs to (0 outside training)
uint64 sequence_number  # per-controller count, for loss detection
float64[3] e_start      # x_e(t) = (x_e, y_e, psi_e) at the interval start [m, m, rad]
float64[3] e_end        # x_e(t + T)
float64 rho             # integral of E + U over the interval
float64 interval        # T [s]
