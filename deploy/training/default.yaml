# The default training configuration: what actually works on the paper's protocol (docs/method.md).
#   curvetrack-offline train --config deploy/training/default.yaml
# writes deploy/policies/default.yaml. Differences from the paper-faithful runs (paper_*.yaml), each
# chosen by experiment (docs/method.md, "Designing the default"):
#  * basis trig9: heading enters as sin(psi_e), 1 - cos(psi_e) (continuous across +-pi), no linear
#    terms (grad V = 0 on the path: no steady offset), positions scaled by L = 50 m;
#  * initial policy: the LQR of the error dynamics linearised at kappa = 0, mapped onto the basis
#    (admissible from every start of the box, unlike the printed W(0));
#  * least squares with a proximal (ridge) pull towards the previous weights: the same fixed points
#    as plain policy iteration, without the jumps that made undamped LS diverge on some seeds;
#  * 2000 samples per evaluation from the same 50 starts every iteration (common random numbers),
#    so W changes only because the policy did; convergence on the relative step ||dW|| / ||W||.
path: ../paths/training.yaml
output: ../policies/default.yaml
basis: trig9
basis_params: [50.0]
initial: lqr
rule: least_squares
max_condition: 1.0e6
ridge: 1.0
batch_size: 2000
interval: 0.1
sample_spacing: 0.5
dt: 0.02
episode_duration: 20.0
cut_radius: 300.0
starts: {x_e: 50.0, y_e: 50.0, psi_e: 3.141592653589793}
fixed_starts: true
max_iterations: 30
tolerance: 0.01
relative_tolerance: true
max_refused: 3
seed: 1
box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
probe_starts: 50
