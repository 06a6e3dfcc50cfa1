# The default configuration's initial policy: the LQR of the error dynamics linearised at kappa = 0
# (v_d = 19, Q = I3, R = I2), mapped onto trig9 (L = 50 m) by matching x_e' P x_e to second order.
basis: trig9
basis_params: [50]
weights: [2500, 821.71026294715728, 0, 12.489995996796807, 0, 99.999999999999957, 0, 0, 0]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
