# curvetrack-sim for learning from flight: the 6-DOF fixed wing in lockstep, sensors for the
# estimator; the learner sets each episode's wind and gusts. Given after airframe_hil.yaml: the HIL
# box and the 5 kg airframe that holds it, the one every evaluation flies (docs/aircraft.md section 9).
sim:
  ros__parameters:
    mode: lockstep
    model: fixed_wing
    publish_state: false
