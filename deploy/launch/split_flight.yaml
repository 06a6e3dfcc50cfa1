# The flight of fly_fixed_wing.yaml split over two hosts: the vehicle (sim, estimator, controller:
# the onboard loop) and the ground station (mission planner, recorder; the learner with
# learn:=true), joined by one link. Here the hosts are network namespaces of this machine that the
# launcher makes with a veth link (10.231.0.1 ground, 10.231.0.2 vehicle) and deletes on exit
# (root); discovery is multicast on the link (deploy/profiles/udp_link.xml). Lockstep, so the flight
# is the one-host flight, step for step (tests/integration/hosts/test_split_flight.cpp checks it).
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml                      # irl, the shipped policy
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml kind:=plos duration:=60
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml record:=run.mcap     # recorded on the ground
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml learn:=true          # learn_flight.yaml, split
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml mode:=realtime record_vehicle:=onboard.mcap
#   deploy/curvetrack-launch deploy/launch/split_flight.yaml --help               # the arguments
# split_flight_discovery_server.yaml: the same with the Fast DDS Discovery Server on the ground.
arguments:
  kind: {default: irl, choices: [irl, plos, nlgl, bs, npfg], doc: "controller law (learn:=false)"}
  policy: {default: "$(repo)/deploy/policies/default.yaml", doc: "kind irl: the policy flown (\"\" = the LQR initial policy)"}
  duration: {default: 120.0, doc: "sim seconds to fly (learn:=false)"}
  record: {default: "", doc: "an MCAP file the ground recorder writes (relative: to the working directory); the sim waits for it"}
  mode: {default: lockstep, choices: [lockstep, realtime], doc: "the sim's loop: lockstep, or realtime (50 Hz wall clock)"}
  record_vehicle: {default: "", doc: "an MCAP file the vehicle's own recorder writes: the onboard loop's state, commands and truth"}
  learn: {default: false, choices: [false, true], doc: "learn from flight as learn_flight.yaml (the learner on the ground) instead of one flight"}
  out: {default: ".", doc: "learn:=true: folder for flight_policy.yaml and flight_checkpoint.yaml"}
  learner_params: {default: "", doc: "learn:=true: a parameters file read after learner_flight.yaml, its keys overriding it (\"\" = none)"}
  ground_ns: {default: ct-ground, doc: "network namespace of the ground host (made and deleted by the launcher)"}
  vehicle_ns: {default: ct-vehicle, doc: "network namespace of the vehicle host (made and deleted by the launcher)"}
grace_period: 5.0
hosts:
  ground: {netns: $(arg ground_ns)}
  vehicle: {netns: $(arg vehicle_ns)}
netns_setup:
  links:
    - {hosts: [ground, vehicle], interfaces: [ct-link, ct-link], addresses: [10.231.0.1/24, 10.231.0.2/24]}
dds_profile: $(repo)/deploy/profiles/udp_link.xml
services:
  # Ground station
  - name: planner
    host: ground
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [$(repo)/deploy/params/planner_hil.yaml, $(repo)/deploy/params/airframe_hil.yaml]
  - name: learner
    if: $(arg learn) == true
    host: ground
    executable: curvetrack-learner
    params_files: [$(repo)/deploy/params/learner_flight.yaml, "$(arg learner_params)"]
    parameters: {output_policy: $(arg out)/flight_policy.yaml, checkpoint_file: $(arg out)/flight_checkpoint.yaml}
    exit_with: true
  - name: recorder                 # everything of /uav1 but the IRL samples; stopped last, the file closed
    if: $(arg record) != ''
    host: ground
    executable: curvetrack-recorder
    args: [--output, "$(arg record)", --namespaces, /uav1, --deny, /uav1/learning/samples]
  # Vehicle: the onboard loop
  - name: onboard_recorder         # the loop as the vehicle saw it, whatever the link does
    if: $(arg record_vehicle) != ''
    host: vehicle
    executable: curvetrack-recorder
    node_name: onboard_recorder
    args: [--output, "$(arg record_vehicle)", --allow, "/uav1/state,/uav1/control/command,/uav1/sim/truth"]
  - name: estimator
    host: vehicle
    executable: curvetrack-estimator
    namespace: /uav1
    params_files: [$(repo)/deploy/params/estimator.yaml]
  - name: controller
    if: $(arg learn) == true
    host: vehicle
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller_flight.yaml]
  - name: controller               # irl: flies `policy`
    if: $(arg learn)-$(arg kind) == false-irl
    host: vehicle
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller.yaml]
    parameters: {kind: irl, policy_file: "$(arg policy)"}
  - name: controller               # the baselines fly no policy
    unless: $(arg learn)-$(arg kind) == false-irl
    if: $(arg learn) == false
    host: vehicle
    executable: curvetrack-controller
    namespace: /uav1
    params_files: [$(repo)/deploy/params/controller.yaml]
    parameters: {kind: $(arg kind)}
  - name: sim
    if: $(arg learn) == true
    host: vehicle
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [$(repo)/deploy/params/airframe_hil.yaml, $(repo)/deploy/params/sim_flight_training.yaml]
    parameters: {mode: $(arg mode), wait_for_recorder: "$(if $(arg record) recorder)"}
  - name: sim
    if: $(arg learn) == false
    host: vehicle
    executable: curvetrack-sim
    namespace: /uav1
    params_files: [$(repo)/deploy/params/sim_fixed_wing.yaml, $(repo)/deploy/params/airframe_hil.yaml]
    parameters: {mode: $(arg mode), duration: $(arg duration), initial_poses: [0.0, 0.0, 0.0, 15.0], wait_for_recorder: "$(if $(arg record) recorder)"}
    exit_with: true
