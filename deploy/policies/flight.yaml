# Learnt from flight: deploy/curvetrack-launch deploy/launch/learn_flight.yaml (lockstep, seed 1; the 6-DOF
# HIL airframe with the estimator, episodes in 0-3 m/s of wind with light gusts; docs/method.md section 4).
basis: trig10
basis_params: [50]
weights: [352.39689645380747, 1694.7152595868019, 42.363254616368963, 157.11976303274096, 2.3208666316642623, 222.53836764046491, -1.4376717450242098, 4.8564440855376949, 7.397821704697205, 22.872615675337205]
Q: [[0.1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 30]]
box: {v_min: 10, v_max: 18, w_max: 0.6}
v_d: 15
iteration: 7
converged: true
residual: 1.0004653258914602
