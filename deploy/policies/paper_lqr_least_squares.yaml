# written by: curvetrack-offline train --config deploy/training/paper_lqr_least_squares.yaml
# WARNING: training did not converge
basis: paper9
basis_params: []
weights: [-468.14791343048034, -248.96783576109172, 5.4873530543490681, -1.3111979015529438, 0.0627353934856706, -0.071972786161116839, -3.9342165962375573, -5.6489745060361987, -1420.6879149805063]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 30
converged: false
residual: 0.18971454601687712
