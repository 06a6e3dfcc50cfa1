# curvetrack-sim for evaluation: the 6-DOF fixed wing in lockstep, sensors for the estimator.
sim:
  ros__parameters:
    mode: lockstep
    model: fixed_wing
    publish_state: false
    duration: 120.0
