# curvetrack-sim for training: kinematic model in lockstep, the state published by the sim itself.
sim:
  ros__parameters:
    mode: lockstep
    model: kinematic
    publish_state: true
    publish_sensors: false
