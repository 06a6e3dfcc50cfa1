# curvetrack-learner: least_squares, 22 iterations, converged
basis: trig9
basis_params: [50]
weights: [5314.3937345330633, 7290.3347295780259, -711.41203320457282, 18168.289084440854, -7094.3797976901506, 9507.4959171422743, -94.96572475662137, -9970.20956904418, 855.0625707712345]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 22
converged: true
residual: 0.71486596521459955
