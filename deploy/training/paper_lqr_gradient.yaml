# Paper-faithful training (docs/method.md): the paper's basis (48), initial weights from the LQR of the linearised error dynamics mapped onto paper9,
# the gradient rule, the paper's protocol (random starts in the box for every batch, episodes
# cut beyond 300 m). The paper gives neither alpha, N nor T: alpha = 1, N = 200 (22 x the basis
# size), T = 0.1 s are our choices. Reproduce:
#   curvetrack-offline train --config deploy/training/paper_lqr_gradient.yaml
path: ../paths/training.yaml
output: ../policies/paper_lqr_gradient.yaml
basis: paper9
initial: lqr
rule: gradient
alpha: 1.0
max_condition: 1.0e6
batch_size: 200
interval: 0.1
sample_spacing: 0.5
dt: 0.02
episode_duration: 20.0
cut_radius: 300.0
starts: {x_e: 50.0, y_e: 50.0, psi_e: 3.141592653589793}
max_iterations: 30
tolerance: 1.0e-3
max_refused: 3
seed: 1
box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
probe_starts: 200
