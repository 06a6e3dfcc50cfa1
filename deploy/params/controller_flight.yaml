# curvetrack-controller while the learner learns from flight (deploy/launch/learn_flight.yaml) and
# for flying the result: the error on the course, the wind-aware feed-forward with preview.
controller:
  ros__parameters:
    use_sim_time: true
    kind: irl
    policy_file: ""
    basis: trig10
    basis_params: [50.0]
    q_diag: [0.1, 1.0, 1.0]       # the learner's flight cost: its LQR initial policy is version 0 here too
    r_diag: [1.0, 30.0]
    heading_source: course
    feedforward: wind_aware
    feedforward_preview: 0.6      # [s] ~ the heading-rate response of the autopilot (tau 0.4 s) plus the EKF
    sample_interval: 0.5          # T [s]: the 6-DOF's error moves little in 0.1 s against gust noise
    sample_spacing: 0.5
