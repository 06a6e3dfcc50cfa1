# Learnt from flight: deploy/curvetrack-launch deploy/launch/learn_flight.yaml (lockstep, seed 1; the 6-DOF
# HIL airframe of deploy/params/airframe_hil.yaml with the estimator, episodes in 0-3 m/s of wind with light
# gusts; docs/method.md section 4).
basis: trig10
basis_params: [50]
weights: [427.61072393572442, 1662.2664254556562, 46.119598592648387, 147.08334884703879, -5.8357852016269849, 205.07648827545944, -2.4211974112876571, -5.3665112545782243, 13.267608063072055, 21.347388576643773]
Q: [[0.1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 30]]
box: {v_min: 10, v_max: 18, w_max: 0.6}
v_d: 15
iteration: 8
converged: true
residual: 0.9984105565009227
