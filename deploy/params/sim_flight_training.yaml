# curvetrack-sim for learning from flight: the 6-DOF fixed wing (flyable HIL airframe) in lockstep,
# sensors for the estimator; the learner sets each episode's wind and gusts. Given after
# airframe_hil.yaml (the HIL box): the 7 kg airframe that deploy/policies/flight.yaml was learnt on.
sim:
  ros__parameters:
    mode: lockstep
    model: fixed_wing
    publish_state: false
    fixed_wing: {mass: 7.0, airspeed_min: 11.0, design_airspeed: 15.0}
