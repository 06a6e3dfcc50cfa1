# curvetrack-estimator in lockstep: one state per /clock step.
estimator:
  ros__parameters:
    use_sim_time: true
    publish_mode: clock
