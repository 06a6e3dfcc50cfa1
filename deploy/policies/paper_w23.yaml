# The paper's printed weights (50), after 23 iterations, on its basis (48), for Table 1's box and v_d.
# Fly: curvetrack-offline evaluate --path deploy/paths/training.yaml --policy deploy/policies/paper_w23.yaml
basis: paper9
basis_params: []
weights: [0.329, 0.002, 0.574, 0.102, 0.074, 0.120, 0.100, 0.103, 3.204]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
