# split_flight.yaml with the Fast DDS Discovery Server instead of multicast discovery: the launcher
# starts fast-discovery-server (server id 0, fastdds-tools) on the ground host at 10.231.0.1:11811
# first and stops it with the rest; every service is its discovery client
# (deploy/profiles/udp_link_client.xml), the recorder a SUPER_CLIENT
# (deploy/profiles/udp_link_super_client.xml), as curvetrack-topic must be:
#   ip netns exec ct-ground curvetrack-topic echo /uav1/mission/path --once \
#       --dds-profile deploy/profiles/udp_link_super_client.xml
# Hosts, link, arguments and services otherwise as split_flight.yaml (network namespaces: root).
#   deploy/curvetrack-launch deploy/launch/split_flight_discovery_server.yaml
#   deploy/curvetrack-launch deploy/launch/split_flight_discovery_server.yaml record:=run.mcap
#   deploy/curvetrack-launch deploy/launch/split_flight_discovery_server.yaml --help
arguments:
  kind: {default: irl, choices: [irl, plos, nlgl, bs, npfg], doc: "controller law (learn:=false)"}
  policy: {default: "$(repo)/deploy/policies/default.yaml", doc: "kind irl: the policy flown (\"\" = the LQR initial policy)"}
  duration: {default: 120.0, doc: "sim seconds to fly (learn:=false)"}
  record: {default: "", doc: "an MCAP file the ground recorder writes (relative: to the working directory); the sim waits for it"}
  mode: {default: lockstep, choices: [lockstep, realtime], doc: "the sim's loop: lockstep, or realtime (50 Hz wall clock)"}
  record_vehicle: {default: "", doc: "an MCAP file the vehicle's own recorder writes: the onboard loop's state, commands and truth"}
  learn: {default: false, choices: [false, true], doc: "learn from flight as learn_flight.yaml (the learner on the ground) instead of one flight"}
  out: {default: ".", doc: "learn:=true: folder for flight_policy.yaml and flight_checkpoint.yaml"}
  ground_ns: {default: ct-ground, doc: "network namespace of the ground host (made and deleted by the launcher)"}
  vehicle_ns: {default: ct-vehicle, doc: "network namespace of the vehicle host (made and deleted by the launcher)"}
grace_period: 5.0
hosts:
  ground: {netns: $(arg ground_ns)}
  vehicle: {netns: $(arg vehicle_ns)}
netns_setup:
  links:
    - {hosts: [ground, vehicle], interfaces: [ct-link, ct-link], addresses: [10.231.0.1/24, 10.231.0.2/24]}
dds_profile: $(repo)/deploy/profiles/udp_link_client.xml   # CLIENT of server 0 at 10.231.0.1:11811
services:
  # Ground station
  - name: discovery_server         # started first
    host: ground
    executable: fast-discovery-server
    dds_profile: ""                # its own transports; it listens on the ground end of the link
    security: false                # a Fast DDS tool: no --security (a secure domain needs its own set-up)
    args: [-i, 0, -l, 10.231.0.1, -p, 11811]
  - name: planner
    host: ground
    executable: curvetrack-planner
    namespace: /uav1
    params_files: [$(repo)/deploy/params/planner_hil.yaml, $(repo)/deploy/params/airframe_hil.yaml]
  - name: learner
    if: $(arg learn) == true
    host: ground
    executable: curvetrack-learner
    params_files: [$(repo)/deploy/params/learner_flight.yaml]
    parameters: {output_policy: $(arg out)/flight_policy.yaml, checkpoint_file: $(arg out)/flight_checkpoint.yaml}
    exit_with: true
  - name: recorder                 # everything of /uav1 but the IRL samples; stopped last, the file closed
    if: $(arg record) != ''
    host: ground
    executable: curvetrack-recorder
    dds_profile: $(repo)/deploy/profiles/udp_link_super_client.xml
    args: [--output, "$(arg record)", --namespaces, /uav1, --deny, /uav1/learning/samples]
  # Vehicle: the onboard loop
  - name: onboard_recorder         # the loop as the vehicle saw it, whatever the link does
    if: $(arg record_vehicle) != ''
    host: vehicle
    executable: curvetrack-recorder
    node_name: onboard_recorder
    dds_profile: $(repo)/deploy/profiles/udp_link_super_client.xml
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
