# curvetrack-learner, phase 1 (kinematic sim in lockstep, Table 1 settings). Episodes are driven
# through sim/command; the learner exits when done (exit_with in the launch file ends the phase).
learner:
  ros__parameters:
    vehicles: [/uav1]
    basis: trig9
    basis_params: [50.0]
    # The method's working set-up (deploy/training/default.yaml, docs/method.md): least squares
    # with a proximal pull, 2000 samples per evaluation from the same starts every iteration,
    # convergence on the relative step ||dW|| / ||W||.
    rule: least_squares          # least_squares | gradient (alpha, passes)
    ridge: 1.0
    max_condition: 1.0e6
    batch_size: 2000
    max_iterations: 30
    tolerance: 0.01
    relative_tolerance: true
    fixed_starts: true
    q_diag: [1.0, 1.0, 1.0]
    r_diag: [1.0, 1.0]
    training: true
    episode_duration: 20.0
    cut_radius: 300.0
    starts: {x_e: 50.0, y_e: 50.0, psi_e: 3.141592653589793}
    seed: 1
    # Admissibility probe of the initial policy first (docs/algorithm.md section 7): 20 episodes of 40 s,
    # converged = |y_e| < 2 m over the last 10 s; its samples are not learnt from.
    probe: {episodes: 20, duration: 40.0, y_tolerance: 2.0, hold: 10.0}
    exit_when_done: true
    # output_policy / checkpoint_file: set in the launch file (relative to the working directory)
