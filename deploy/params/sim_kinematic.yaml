# curvetrack-sim flying the kinematic model (46) — the training model — in lockstep, with a
# perfect `state` (no estimator) for fast training runs:
#   curvetrack-sim --params-file deploy/params/sim_kinematic.yaml
sim:
  ros__parameters:
    mode: lockstep              # or realtime
    model: kinematic
    dt: 0.02                    # [s] command zero-order hold
    vehicles: [/uav1]
    seed: 1
    lockstep_timeout: 1.0       # [s] wall time per step before stepping with the last command
    startup_timeout: 10.0       # [s] wait for the controller (and estimator) before step 0
    publish_state: true         # perfect VehicleState on /uav1/state from truth
    publish_sensors: true
    initial_poses: [0.0, 0.0, 0.0, 19.0]   # x [m], y [m], psi [rad], airspeed [m/s]
    altitude: 100.0
    box: {v_min: 14.0, v_max: 24.0, w_max: 0.6}   # actuator box (Table 1): clipped + counted
    wind:
      steady: [0.0, 0.0]        # [m/s] east, north
      gusts: none               # none | light | moderate
    map_radius: 100000.0        # resets beyond this |x| or |y| are refused
    max_steps: 0                # 0: run until stopped
    duration: 0.0
    summary_file: ""
