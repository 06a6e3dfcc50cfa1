# One flight of phase 2's shape: a controller on the 6-DOF sim with the estimator, on the HIL path
# (Table 2, v_d = 15 m/s from deploy/paths/hil.yaml) in the HIL box 10 <= u_v <= 18 m/s,
# |u_w| <= 0.6 rad/s, with the airframe that can hold it (both: deploy/params/airframe_hil.yaml,
# as the paper experiment flies). Ends when the sim reaches `duration` (exit_with), or when the
# vehicle crashes; the last lines are the sim's flight summary.
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml                 # irl, the shipped policy
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml kind:=plos      # or nlgl, bs, npfg
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml policy:=my_policy.yaml duration:=60
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml record:=run.mcap  # recorded from step 0
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml mode:=realtime    # 50 Hz of wall time
#   deploy/curvetrack-launch deploy/launch/fly_fixed_wing.yaml --help          # the arguments
arguments:
  kind: {default: irl, choices: [irl, plos, nlgl, bs, npfg], doc: "controller law"}
  policy: {default: "$(repo)/deploy/policies/default.yaml", doc: "kind irl: the policy flown (\"\" = the LQR initial policy)"}
  duration: {default: 120.0, doc: "sim seconds to fly"}
  heading_source: {default: heading, choices: [heading, course], doc: "angle of the tracking error (course: ground velocity, for wind)"}
  record: {default: "", doc: "an MCAP file to record the flight to (relative: to the working directory); the sim waits for the recorder"}
  mode: {default: lockstep, choices: [lockstep, realtime], doc: "the sim's loop: lockstep, or realtime (50 Hz wall clock; no wait for the recorder or the loop: the recording and the loop's first answers may miss the first steps)"}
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
  - name: controller               # irl: flies `policy`
    if: $(arg kind) == irl
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller.yaml]
    parameters: {kind: irl, policy_file: "$(arg policy)", heading_source: $(arg heading_source)}
  - name: controller               # the baselines fly no policy
    unless: $(arg kind) == irl
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller.yaml]
    parameters: {kind: $(arg kind), heading_source: $(arg heading_source)}
  - name: recorder                 # everything of /uav1 but the IRL samples; stopped last, the file closed
    if: $(arg record) != ''
    executable: curvetrack-recorder
    args: [--output, "$(arg record)", --namespaces, /uav1, --deny, /uav1/learning/samples]
  - name: sim
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [$(repo)/deploy/params/sim_fixed_wing.yaml, $(repo)/deploy/params/airframe_hil.yaml]
    parameters: {mode: $(arg mode), duration: $(arg duration), initial_poses: [0.0, 0.0, 0.0, 15.0], wait_for_recorder: "$(if $(arg record) recorder)"}
    exit_with: true
