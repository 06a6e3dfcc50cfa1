# curvetrack-learner: least_squares, 23 iterations, converged
basis: trig9
basis_params: [50]
weights: [5409.1243925759363, 7211.4534310219069, -711.69803250270127, 18281.043604115439, -7264.209320611255, 9439.5209235057355, -72.257527778677527, -10087.352001374202, 834.15855934496426]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 23
converged: true
residual: 0.714568936972449
