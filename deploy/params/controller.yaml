# curvetrack-controller (onboard). kind: irl | plos | nlgl | bs.
# irl flies policy_file from the start (version 0) and applies newer learning/policy versions;
# without policy_file it starts from the LQR initial policy of `basis`. The baselines fly no
# policy: give policy_file only with kind irl (deploy/launch/fly_fixed_wing.yaml does, from its
# `policy` argument, default deploy/policies/default.yaml).
controller:
  ros__parameters:
    use_sim_time: true
    kind: irl
    basis: trig9
    basis_params: [50.0]
    sample_interval: 0.1       # IRL interval T [s]
    sample_spacing: 0.0        # back to back
    control_period: 0.02       # the sim's dt: grid of the stale-state watchdog
    state_timeout: 0.5         # [s] -> safe command u_v = v_d (clamped), u_w = 0
    heading_source: heading    # heading (the paper) | course (ground velocity, for wind)
