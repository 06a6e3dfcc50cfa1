# Phase 2 shape: one controller on the 6-DOF sim with the estimator, on the HIL path (Table 2,
# 10 <= u_v <= 18). Ends when the sim reaches its duration (exit_with). Pick the controller with
# the controller's `kind` (irl, plos, nlgl, bs) and `policy_file` parameters below.
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml
grace_period: 5.0
services:
  - name: planner
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [../params/planner_hil.yaml]
  - name: estimator
    executable: curvetrack-estimator
    namespace: /uav1
    params_files: [../params/estimator.yaml]
  - name: controller
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [../params/controller.yaml]
    parameters: {kind: irl}
  - name: sim
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [../params/sim_fixed_wing.yaml]
    parameters: {box.v_min: 10.0, box.v_max: 18.0, initial_poses: [0.0, 0.0, 0.0, 15.0]}
    exit_with: true
