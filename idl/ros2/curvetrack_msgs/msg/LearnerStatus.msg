# /learner/status — progress of the ground-station learner. QoS: reliable, keep_last 10.
# Field for field idl/LearnerStatus.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header
string phase              # "probing", "collecting", "updating", "converged", "stopped"
uint32 iteration          # policy-iteration index k
uint32 policy_version     # version last published
float64 delta_w           # ||W(k) - W(k-1)||
uint32 batch_size         # samples used by the last update
uint64 samples_received   # all samples since start
uint64 samples_dropped    # samples of another policy version, or invalid
float64 condition_number  # of the last least-squares batch (0 for the gradient rule)
float64 eta               # estimated time to max_iterations [s], -1 if unknown
