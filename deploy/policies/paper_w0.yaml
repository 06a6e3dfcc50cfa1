# The paper's printed weights (49), on its basis (48), for Table 1's box and v_d.
# Fly: curvetrack-offline evaluate --path deploy/paths/training.yaml --policy deploy/policies/paper_w0.yaml
basis: paper9
basis_params: []
weights: [0.1, 0.1, 0.5, 0.1, 0.1, 0.1, 0.1, 0.1, 0.5]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
