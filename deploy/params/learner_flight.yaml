# curvetrack-learner, learning from flight: the 6-DOF fixed wing with its autopilot, the estimator
# in the loop, in wind and gusts (deploy/launch/learn_flight.yaml; docs/method.md, "Learning from
# flight"). Episodes as in phase 1 (random errors |x_e|, |y_e| <= 50 m, |psi_e| <= pi at random VTP
# positions), on the mission's path and box (the HIL path, 10 <= u_v <= 18, v_d = 15).
learner:
  ros__parameters:
    vehicles: [/uav1]
    basis: trig10                # trig9 + (1 - cos psi)^3: steep towards a reversed heading, flat near the path
    basis_params: [50.0]
    rule: least_squares
    ridge: 1.0
    rho_scale: 1.0               # relative residuals: transients (rho ~ 1e3) do not swamp the near field
    max_condition: 1.0e6
    batch_size: 2000
    max_iterations: 12
    tolerance: 0.01
    relative_tolerance: true
    fixed_starts: true
    # The flight cost (docs/method.md): along-track timing weighs 10x less than the path, and heading
    # rate feedback is costly enough that the policy stays within what the roll loop can follow.
    q_diag: [0.1, 1.0, 1.0]
    r_diag: [1.0, 30.0]
    # A candidate is kept only if its batch, flown from the same starts in the same air, costs less
    # and tracks no worse than the incumbent's.
    improvement: safeguarded
    safeguard: {initial_step: 1.0, min_step: 0.05, tracking_tolerance: 0.0, tracking_region: [10.0, 5.0, 0.3]}
    training: true
    episode_duration: 20.0
    cut_radius: 300.0
    starts: {x_e: 50.0, y_e: 50.0, psi_e: 3.141592653589793}
    episode_wind: [0.0, 3.0]     # each episode: a steady wind of random direction up to 3 m/s ...
    episode_gusts: light         # ... with light Dryden gusts of its own seed
    seed: 1
    probe: {episodes: 10, duration: 40.0, y_tolerance: 2.0, hold: 10.0}
    exit_when_done: true
