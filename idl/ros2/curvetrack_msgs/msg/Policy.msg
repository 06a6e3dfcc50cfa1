# /NS/learning/policy — the critic weights that define the policy. QoS: latched
# (reliable, transient_local, keep_last 1). The controller applies a newer version atomically.
# Field for field idl/Policy.idl (tests/idl/ros2_interfaces.py checks it).

std_msgs/Header header
uint32 version          # increases with every improvement step
string basis            # critic basis name, e.g. "paper9", "quadratic6"
float64[] basis_params  # basis parameters (e.g. state scales), basis-specific
float64[] weights       # critic weights W, V(x_e) = W' sigma(x_e)
float64[9] q            # state cost Q, row-major 3x3
float64[4] r            # input cost R, row-major 2x2 (diagonal used)
uint32 iteration        # policy-iteration index k
float64 residual        # relative Bellman residual of the evaluation that gave W
bool converged          # ||W(k+1) - W(k)|| < tol
