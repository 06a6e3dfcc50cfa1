# curvetrack-learner: least_squares, 21 iterations, converged
basis: trig9
basis_params: [50]
weights: [5275.97737104352, 7321.7543482279325, -732.05438866759243, 18120.987339252406, -7027.1247636573107, 9515.2205205426326, -8.34607042919332, -9933.53048945198, 905.49538640052833]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 21
converged: true
residual: 0.71514163247342666
