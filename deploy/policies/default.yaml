# written by: curvetrack-offline train --config deploy/training/default.yaml
basis: trig9
basis_params: [50]
weights: [5047.71698923756, 6259.9433401536335, 1158.3542444500922, 17064.723542960281, -6446.6293647843559, 7836.1886711804163, 8.8323827775035415, -8089.7513825319693, -2120.522680681262]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 22
converged: true
residual: 0.58471583133966065
