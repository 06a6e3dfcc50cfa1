# Phase 1: IRL training on the kinematic sim in lockstep. Ends when the learner is done
# (exit_with) and writes the policy and a checkpoint into `out` (default: the working directory).
#   deploy/curvetrack-launch deploy/launch/train_kinematic.yaml
#   deploy/curvetrack-launch deploy/launch/train_kinematic.yaml out:=/tmp/training
arguments:
  out: {default: ".", doc: "folder for trained_policy.yaml and learner_checkpoint.yaml (relative: to the working directory)"}
grace_period: 5.0
services:
  - name: planner
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [$(repo)/deploy/params/planner.yaml]
  - name: controller
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller_training.yaml]
  - name: learner
    executable: curvetrack-learner
    params_files: [$(repo)/deploy/params/learner_training.yaml]
    parameters: {output_policy: $(arg out)/trained_policy.yaml, checkpoint_file: $(arg out)/learner_checkpoint.yaml}
    exit_with: true
  - name: sim
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [$(repo)/deploy/params/sim_training.yaml]
