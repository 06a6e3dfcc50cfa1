# written by: curvetrack-offline train --config deploy/training/paper_w0_gradient.yaml
basis: paper9
basis_params: []
weights: [0.054760609600942825, 0.1223583281121771, 0.49744405961258314, -0.06098341989895005, 0.13190519996745395, 0.12498376029755205, 0.663119320623307, 0.18149853239597208, 0.50004401020324929]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 14
converged: true
residual: 1.0740620258153264
