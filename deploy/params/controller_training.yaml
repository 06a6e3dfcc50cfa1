# curvetrack-controller while the learner trains: starts from the LQR initial policy (version 0)
# and flies every newer version the learner publishes.
controller:
  ros__parameters:
    use_sim_time: true
    kind: irl
    policy_file: ""
    basis: trig9
    basis_params: [50.0]
    sample_interval: 0.1         # IRL interval T [s]
    sample_spacing: 0.5          # one sample start every 0.5 s (as the offline trainer)
