# Phase 1: IRL training on the kinematic sim in lockstep. Ends when the learner is done
# (exit_with) and writes trained_policy.yaml (and a checkpoint) in the working directory.
#   deploy/curvetrack-launch deploy/launch/train_kinematic.yaml
grace_period: 5.0
services:
  - name: planner
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [../params/planner.yaml]
  - name: controller
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [../params/controller_training.yaml]
  - name: learner
    executable: curvetrack-learner
    params_files: [../params/learner_training.yaml]
    parameters: {output_policy: trained_policy.yaml, checkpoint_file: learner_checkpoint.yaml}
    exit_with: true
  - name: sim
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [../params/sim_training.yaml]
