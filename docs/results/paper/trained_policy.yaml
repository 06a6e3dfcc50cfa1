# curvetrack-learner: least_squares, 21 iterations, converged
basis: trig9
basis_params: [50]
weights: [5211.9350262112148, 7388.63504907058, -736.17129837583036, 18066.605972682246, -6868.5143251257123, 9549.1351217328865, -111.42720974044569, -9842.8484868274336, 835.7093656788054]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 21
converged: true
residual: 0.7156162381830089
