# Learning from flight in lockstep: planner (HIL mission), the 6-DOF sim, estimator, controller and
# learner. Ends when the learner is done (exit_with) and writes flight_policy.yaml (and a checkpoint)
# in the working directory.
#   deploy/curvetrack-launch deploy/launch/learn_flight.yaml
grace_period: 5.0
services:
  - name: planner
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [$(repo)/deploy/params/planner_hil.yaml, $(repo)/deploy/params/airframe_hil.yaml]
  - name: estimator
    executable: curvetrack-estimator
    namespace: /uav1
    params_files: [$(repo)/deploy/params/estimator.yaml]
  - name: controller
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller_flight.yaml]
  - name: learner
    executable: curvetrack-learner
    params_files: [$(repo)/deploy/params/learner_flight.yaml]
    parameters: {output_policy: flight_policy.yaml, checkpoint_file: flight_checkpoint.yaml}
    exit_with: true
  - name: sim
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [$(repo)/deploy/params/airframe_hil.yaml, $(repo)/deploy/params/sim_flight_training.yaml]
