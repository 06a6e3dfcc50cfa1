#!/usr/bin/env python3
"""The paper experiment end to end (README: deploy/run-experiment.sh, which builds first).

    deploy/experiments/paper/run.py [--out DIR] [--quick] [--publish] [--bin-dir DIR] [--policy FILE]
        [--wind E,N] [--seed N] [--no-flight-learning] [--fleet N]

Phase 1 (learning): IRL policy iteration on the kinematic sim in lockstep on deploy/paths/training.yaml
  with the Table 1 settings (v_d 19 m/s, 14 <= u_v <= 24, |u_w| <= 0.6, Q = I, R = I), learner in
  training mode with the method's default configuration (deploy/params/learner_training.yaml), the
  recorder on /learner/status, /uav1/learning/policy and every vehicle's learning/samples -> OUT/training.mcap.
  Fleet training (--fleet N, default FLEET_VEHICLES): N vehicles /uav1../uavN step together in the one
  lockstep sim, one controller process serves them all (a command topic per vehicle), one learner learns
  from all; with fixed starts they fly the episodes one vehicle would, and the learner takes the samples
  in episode order, so the policy is the one vehicle's (--fleet 1). Ends when the learner stops
  (converged, or max_iterations) -> OUT/trained_policy.yaml.
Phase 2 (evaluation): per controller (irl with the phase-1 policy, plos, nlgl, bs, npfg) the 6-DOF fixed
  wing in lockstep on deploy/paths/hil.yaml (closed, v_d 15) with the HIL box and the airframe that
  holds it (deploy/params/airframe_hil.yaml: 10 <= u_v <= 18, 5 kg, airspeed_min 9.5), steady wind plus
  light Dryden gusts (--wind, default 3,0 m/s; --seed, default 7), the estimator, the controller, the recorder -> OUT/<kind>.mcap.
  Every controller starts from the same pose: 30 m left of the path start, heading 0.5 rad further
  left than the path tangent (pointing away from the path), airspeed 15 m/s.
Phase 3 (learning from flight): deploy/launch/learn_flight.yaml's set-up -- the learner trains from the
  controller's samples on the 6-DOF airframe with the estimator, in seeded wind and gusts -> OUT/flight_policy.yaml.
Phase 4 (sweeps): deploy/experiments/sweep/run.py, the five controllers (irl with the phase-3 policy) over
  0 and 3 m/s winds from 4 directions and 2 gust seeds, with the paper's VTP -> OUT/report/sweep/ and with
  vtp: progress (beyond the paper) -> OUT/report/sweep_progress/ (--no-flight-learning skips 3 and 4).
Report: curvetrack-report over the phase-2 recordings -> OUT/report/ (report.md, metrics.csv, SVGs),
  plus OUT/report/README.md with the settings, wall times and the command.
--quick: a smoke version (batch 200, at most 6 iterations, 40 s flights) for tests.
--publish: also copy the report to docs/results/paper/ (the committed copy).
--policy FILE: skip phase 1 and evaluate FILE as the irl policy.

Python 3 standard library + python3-yaml. Ctrl-C (SIGINT) or SIGTERM stops the running phase cleanly
(the launcher stops every service) and exits 130 / 143. Exit codes: 0 ok, 1 a phase failed, 2 bad input.
"""

import argparse
import csv
import datetime
import json
import math
import os
import platform
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.stderr.write("run.py: error: python3-yaml is required (apt-get install python3-yaml)\n")
    sys.exit(2)

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
DEPLOY = os.path.join(REPO, "deploy")
LAUNCHER = os.path.join(DEPLOY, "launch", "curvetrack-launch")
PUBLISH_DIR = os.path.join(REPO, "docs", "results", "paper")
CONTROLLERS = ["irl", "plos", "nlgl", "bs", "npfg"]
SWEEP = os.path.join(REPO, "deploy", "experiments", "sweep", "run.py")
NS = "/uav1"
# Phase 1's vehicles: the fastest fleet measured on a 2-core machine (docs/performance.md, "Fleet training").
FLEET_VEHICLES = 10

# Phase 2 set-up, one place (documented in the report README). The vehicle -- the HIL box and the
# airframe that can hold it -- is deploy/params/airframe_hil.yaml, as for deploy/launch/fly_fixed_wing.yaml.
VEHICLE_FILE = os.path.join(DEPLOY, "params", "airframe_hil.yaml")


def hil_vehicle():
    """The box and airframe of VEHICLE_FILE, for the README (the services read the file itself)."""
    with open(VEHICLE_FILE) as f:
        doc = yaml.safe_load(f)
    shared = doc["/**"]["ros__parameters"]
    sim = doc["sim"]["ros__parameters"]
    return {"box": dict(shared["box"]), "airspeed_min": shared["fixed_wing"]["airspeed_min"],
            "airspeed_max": shared["fixed_wing"]["airspeed_max"], "mass": sim["fixed_wing"]["mass"],
            "design_airspeed": sim["fixed_wing"]["design_airspeed"]}


HIL = {
    "wind_steady": [3.0, 0.0],  # [m/s] east, north
    "gusts": "light",
    "seed": 7,
    "offset": 30.0,          # [m] to the left of the path start (along the path normal)
    "heading_error": 0.5,    # [rad] added to the path tangent (left, away from the path)
    "airspeed": 15.0,
    "heading_source": "course",
}
# Phase 3 (learning from flight): deploy/launch/learn_flight.yaml's set-up. Phase 4 sweeps twice, with
# deploy/params/controller_flight.yaml plus each variant's settings: the paper's time-parameterised VTP,
# and the progress-adaptive target point (beyond the paper, docs/method.md section 4).
FLIGHT_CONTROLLER = {}
SWEEPS = [("sweep", "the paper's VTP", {}), ("sweep_progress", "vtp: progress", {"vtp": "progress"})]
FULL = {"duration": 200.0, "learner": {}, "controller_training": {},
        "flight_learner": {},
        "sweep": ["--wind-speeds", "0,3", "--wind-directions", "4", "--seeds", "1,2", "--duration", "200"]}
QUICK = {"duration": 40.0,
         "learner": {"batch_size": 200, "max_iterations": 6, "probe.episodes": 3},
         "controller_training": {"sample_spacing": 0.0},
         "flight_learner": {"batch_size": 120, "max_iterations": 2, "episode_duration": 10.0, "probe.episodes": 0},
         "sweep": ["--winds", "0,0;3,0", "--seeds", "1", "--duration", "60"]}


class Stopped(Exception):
    def __init__(self, signum):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class PhaseFailed(Exception):
    pass


class Runner:
    """Runs one child (the launcher, the report) in its own process group; a SIGINT/SIGTERM to us is
    forwarded to it (the launcher then stops its services in order) and we wait for it to finish."""

    def __init__(self):
        self.child = None
        self.stop_signal = 0
        signal.signal(signal.SIGINT, self.on_signal)
        signal.signal(signal.SIGTERM, self.on_signal)

    def on_signal(self, signum, _frame):
        if not self.stop_signal:
            self.stop_signal = signum
        if self.child and self.child.poll() is None:
            try:
                os.killpg(self.child.pid, signum)
            except ProcessLookupError:
                pass

    def run(self, argv, log_path, env, echo):
        """Runs argv, its output into log_path; echo(line) decides which lines show on our stdout."""
        if self.stop_signal:
            raise Stopped(self.stop_signal)
        with open(log_path, "w") as log:
            log.write("$ %s\n" % " ".join(shlex.quote(a) for a in argv))
            log.flush()
            self.child = subprocess.Popen(argv, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                          stderr=subprocess.STDOUT, start_new_session=True)
            for raw in iter(self.child.stdout.readline, b""):
                line = raw.decode("utf-8", "replace").rstrip("\n")
                log.write(line + "\n")
                if echo(line):
                    say("  " + line)
            code = self.child.wait()
            self.child.stdout.close()
        self.child = None
        if self.stop_signal:
            raise Stopped(self.stop_signal)
        return code


def say(text):
    sys.stdout.write("%s\n" % text)
    sys.stdout.flush()


def stamp():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%H:%M:%S UTC")


# --- geometry of the HIL path start (common/path: periodic uniform cubic B-spline, WGS-84 -> ENU) -----

def ecef(lat_deg, lon_deg, h=0.0):
    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2.0 - f)
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = a / math.sqrt(1.0 - e2 * math.sin(lat) ** 2)
    return ((n + h) * math.cos(lat) * math.cos(lon), (n + h) * math.cos(lat) * math.sin(lon),
            (n * (1.0 - e2) + h) * math.sin(lat))


def to_enu(origin, point):
    lat0, lon0 = math.radians(origin[0]), math.radians(origin[1])
    o, p = ecef(*origin), ecef(*point)
    d = [p[i] - o[i] for i in range(3)]
    east = -math.sin(lon0) * d[0] + math.cos(lon0) * d[1]
    north = (-math.sin(lat0) * math.cos(lon0) * d[0] - math.sin(lat0) * math.sin(lon0) * d[1]
             + math.cos(lat0) * d[2])
    return east, north


def path_start(path_file):
    """(x, y, tangent heading) at s = 0 of a closed path file: (P_last + 4 P_0 + P_1) / 6, tangent
    along P_1 - P_last (path.hpp), with the waypoints converted as path_file.cpp does."""
    with open(path_file) as f:
        doc = yaml.safe_load(f)
    if not doc.get("closed"):
        raise ValueError("%s: the evaluation path must be closed" % path_file)
    wps = [tuple(float(c) for c in w) for w in doc["waypoints"]]
    if doc.get("frame") == "wgs84":
        origin = tuple(doc.get("origin", wps[0]))
        pts = [to_enu(origin, w) for w in wps]
    else:
        pts = wps
    if len(pts) > 1 and math.hypot(pts[0][0] - pts[-1][0], pts[0][1] - pts[-1][1]) < 1e-9:
        pts = pts[:-1]
    p_last, p0, p1 = pts[-1], pts[0], pts[1]
    x = (p_last[0] + 4.0 * p0[0] + p1[0]) / 6.0
    y = (p_last[1] + 4.0 * p0[1] + p1[1]) / 6.0
    return x, y, math.atan2(p1[1] - p_last[1], p1[0] - p_last[0])


def initial_pose(path_file):
    x, y, tangent = path_start(path_file)
    nx, ny = -math.sin(tangent), math.cos(tangent)  # left normal
    psi = math.atan2(math.sin(tangent + HIL["heading_error"]), math.cos(tangent + HIL["heading_error"]))
    return [round(x + HIL["offset"] * nx, 3), round(y + HIL["offset"] * ny, 3), round(psi, 6), HIL["airspeed"]]


# --- launch files ---------------------------------------------------------------------------------------

def params(name):
    return os.path.join(DEPLOY, "params", name)


def recorder_service(output, allow=None, namespaces=None, deny=None):
    args = ["--output", output]
    if allow:
        args += ["--allow", ",".join(allow)]
    if namespaces:
        args += ["--namespaces", ",".join(namespaces)]
    if deny:
        args += ["--deny", ",".join(deny)]
    # Not exit_with and stopped last by the launcher's SIGTERM: the file is then closed indexed.
    return {"name": "recorder", "executable": "curvetrack-recorder", "args": args}


def training_launch(out, mode, vehicles):
    fleet = ["/uav%d" % (i + 1) for i in range(vehicles)]
    box = {"box.v_min": 14.0, "box.v_max": 24.0, "box.w_max": 0.6}
    planners = [{"name": "planner" if len(fleet) == 1 else "planner" + ns.replace("/", "_"),
                 "executable": "curvetrack-planner", "namespace": ns,
                 "params_files": [params("planner.yaml")], "parameters": dict(box)} for ns in fleet]
    return {
        "grace_period": 10.0,
        "services": [
            *planners,
            recorder_service(os.path.join(out, "training.mcap"),
                             allow=["/learner/status", NS + "/learning/policy", NS + "/mission/path"] +
                                   [ns + "/learning/samples" for ns in fleet]),
            {"name": "controller", "executable": "curvetrack-controller", "namespace": NS,
             "params_files": [params("controller_training.yaml")],
             "parameters": dict(mode["controller_training"], vehicles=fleet)},
            {"name": "learner", "executable": "curvetrack-learner",
             "params_files": [params("learner_training.yaml")],
             "parameters": dict({"output_policy": os.path.join(out, "trained_policy.yaml"),
                                 "checkpoint_file": os.path.join(out, "learner_checkpoint.yaml"),
                                 "q_diag": [1.0, 1.0, 1.0], "r_diag": [1.0, 1.0], "vehicles": fleet}, **mode["learner"]),
             "exit_with": True, "start_delay": 1.0},
            {"name": "sim", "executable": "curvetrack-sim", "namespace": NS,
             "params_files": [params("sim_training.yaml")],
             "parameters": dict(box, seed=1, vehicles=fleet,
                                summary_file=os.path.join(out, "logs", "training_sim_summary.yaml"))},
        ],
    }


def hil_loop(controller_file, controller_parameters):
    """The planner (HIL mission and vehicle), the estimator and the controller of a 6-DOF flight."""
    return [
        {"name": "planner", "executable": "curvetrack-planner", "namespace": NS,
         "params_files": [params("planner_hil.yaml"), VEHICLE_FILE]},
        {"name": "estimator", "executable": "curvetrack-estimator", "namespace": NS,
         "params_files": [params("estimator.yaml")]},
        {"name": "controller", "executable": "curvetrack-controller", "namespace": NS,
         "params_files": [controller_file], "parameters": controller_parameters},
    ]


def flight_launch(out, kind, policy, pose, duration):
    sim = {"wind.steady": HIL["wind_steady"], "wind.gusts": HIL["gusts"], "seed": HIL["seed"],
           "initial_poses": pose, "duration": duration, "wait_for_recorder": "recorder",
           "summary_file": os.path.join(out, "logs", "%s_sim_summary.yaml" % kind)}
    controller = {"kind": kind, "heading_source": HIL["heading_source"]}
    if kind == "irl":
        controller["policy_file"] = policy
    return {
        "grace_period": 10.0,
        "services": [
            *hil_loop(params("controller.yaml"), controller),
            recorder_service(os.path.join(out, "%s.mcap" % kind), namespaces=[NS],
                             deny=[NS + "/sensors/*", NS + "/learning/samples"]),
            # Started last, after discovery has matched the others: its lockstep start waits for the
            # controller and estimator, and (wait_for_recorder) until the recorder reads every loop topic.
            {"name": "sim", "executable": "curvetrack-sim", "namespace": NS,
             "params_files": [params("sim_fixed_wing.yaml"), VEHICLE_FILE], "parameters": sim,
             "exit_with": True, "start_delay": 2.0},
        ],
    }


def flight_learning_launch(out, mode):
    """Phase 3: deploy/launch/learn_flight.yaml with the output in OUT."""
    return {
        "grace_period": 10.0,
        "services": [
            *hil_loop(params("controller_flight.yaml"), dict(FLIGHT_CONTROLLER)),
            {"name": "learner", "executable": "curvetrack-learner", "params_files": [params("learner_flight.yaml")],
             "parameters": dict({"output_policy": os.path.join(out, "flight_policy.yaml"),
                                 "checkpoint_file": os.path.join(out, "flight_checkpoint.yaml")},
                                **mode["flight_learner"]),
             "exit_with": True},
            {"name": "sim", "executable": "curvetrack-sim", "namespace": NS,
             "params_files": [VEHICLE_FILE, params("sim_flight_training.yaml")],
             "parameters": {"summary_file": os.path.join(out, "logs", "flight_learning_sim_summary.yaml")}},
        ],
    }


VEHICLE_SERVICES = {"sim", "estimator", "controller"}  # the onboard loop; the rest is the ground station's


def on_netns_hosts(doc, run_id):
    """doc split as deploy/launch/split_flight.yaml is: the onboard loop on a vehicle host, the rest on
    a ground host, two network namespaces (made and deleted by the launcher) joined by a veth link
    with multicast discovery on it only (deploy/profiles/udp_link.xml). Root only."""
    out = dict(doc)
    out["hosts"] = {"ground": {"netns": "ctg-%s" % run_id}, "vehicle": {"netns": "ctv-%s" % run_id}}
    out["netns_setup"] = {"links": [{"hosts": ["ground", "vehicle"], "interfaces": ["ct-link", "ct-link"],
                                     "addresses": ["10.231.0.1/24", "10.231.0.2/24"]}]}
    out["dds_profile"] = os.path.join(DEPLOY, "profiles", "udp_link.xml")
    out["services"] = [dict(s, host="vehicle" if s["name"] in VEHICLE_SERVICES else "ground") for s in doc["services"]]
    return out


def write_yaml(path, doc, comment):
    with open(path, "w") as f:
        f.write("# %s (generated by deploy/experiments/paper/run.py)\n" % comment)
        yaml.safe_dump(doc, f, default_flow_style=False, sort_keys=False)


def read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        return {}


def vehicle_summary(summary):
    vehicles = summary.get("vehicles")
    if isinstance(vehicles, list) and vehicles:
        return vehicles[0] if isinstance(vehicles[0], dict) else {}
    if isinstance(vehicles, dict) and vehicles:
        v = next(iter(vehicles.values()))
        return v if isinstance(v, dict) else {}
    return {}


# --- the experiment -------------------------------------------------------------------------------------

def find_bin_dir(arg):
    for d in [arg, os.environ.get("CURVETRACK_BIN_DIR"), os.path.join(REPO, "build", "bin")]:
        if d and os.path.isfile(os.path.join(d, "curvetrack-sim")):
            return os.path.abspath(d)
    return None


def main(argv):
    parser = argparse.ArgumentParser(prog="run-experiment", description="The paper experiment: train, evaluate, report.")
    parser.add_argument("--out", help="output folder (default: build/experiments/paper-<UTC timestamp>)")
    parser.add_argument("--quick", action="store_true", help="short smoke version (few iterations, 40 s flights)")
    parser.add_argument("--publish", action="store_true", help="also copy the report to docs/results/paper/")
    parser.add_argument("--bin-dir", help="executables (default: $CURVETRACK_BIN_DIR, else build/bin)")
    parser.add_argument("--policy", help="skip phase 1 and evaluate this policy YAML as irl")
    parser.add_argument("--wind", default="3,0", help="phase 2's steady wind E,N [m/s] (default 3,0)")
    parser.add_argument("--seed", default="7", help="phase 2's gust seed (default 7)")
    parser.add_argument("--no-flight-learning", action="store_true",
                        help="skip phases 3 and 4 (learning from flight, the sweep)")
    parser.add_argument("--hosts", choices=["local", "netns"], default="local",
                        help="netns: every flight split over a ground and a vehicle network namespace (root; "
                             "docs/deployment.md)")
    parser.add_argument("--fleet", type=int, default=FLEET_VEHICLES,
                        help="phase 1's vehicles, stepping together in one lockstep sim (default %d; 1: one vehicle; "
                             "the same policy either way)" % FLEET_VEHICLES)
    parser.add_argument("--command", help=argparse.SUPPRESS)  # the user's command line, for the README
    args = parser.parse_args(argv)
    if not 1 <= args.fleet <= 64:
        sys.stderr.write("run-experiment: error: --fleet %d: expected 1 to 64 vehicles\n" % args.fleet)
        return 2
    if args.hosts == "netns" and os.geteuid() != 0:
        sys.stderr.write("run-experiment: error: --hosts netns needs root (the launcher makes network namespaces)\n")
        return 2

    bin_dir = find_bin_dir(args.bin_dir)
    if not bin_dir:
        sys.stderr.write("run-experiment: error: no curvetrack executables found (--bin-dir, $CURVETRACK_BIN_DIR, "
                         "build/bin): build first (deploy/bootstrap.sh)\n")
        return 2
    for exe in ["curvetrack-planner", "curvetrack-sim", "curvetrack-estimator", "curvetrack-controller",
                "curvetrack-learner", "curvetrack-recorder", "curvetrack-report"]:
        if not os.access(os.path.join(bin_dir, exe), os.X_OK):
            sys.stderr.write("run-experiment: error: %s is not built (in %s)\n" % (exe, bin_dir))
            return 2
    if args.policy and not os.path.isfile(args.policy):
        sys.stderr.write("run-experiment: error: --policy %s: no such file\n" % args.policy)
        return 2
    try:
        wind = [float(v) for v in args.wind.split(",")]
        if len(wind) != 2 or not all(math.isfinite(v) for v in wind):
            raise ValueError
    except ValueError:
        sys.stderr.write("run-experiment: error: --wind %s: expected two finite numbers E,N [m/s]\n" % args.wind)
        return 2
    if not args.seed.isdigit():
        sys.stderr.write("run-experiment: error: --seed %s: expected a non-negative integer\n" % args.seed)
        return 2
    HIL["wind_steady"] = wind
    HIL["seed"] = int(args.seed)

    started_utc = datetime.datetime.now(datetime.timezone.utc)
    out = os.path.abspath(args.out or os.path.join(REPO, "build", "experiments",
                                                    "paper-" + started_utc.strftime("%Y%m%d-%H%M%S")))
    os.makedirs(os.path.join(out, "logs"), exist_ok=True)
    os.makedirs(os.path.join(out, "launch"), exist_ok=True)
    mode = QUICK if args.quick else FULL
    env = dict(os.environ)
    env["CURVETRACK_BIN_DIR"] = bin_dir
    runner = Runner()
    walls = {}
    command = args.command or "deploy/experiments/paper/run.py " + " ".join(shlex.quote(a) for a in argv)
    t_all = time.monotonic()
    say("[experiment] %s run, output in %s (%s)" % ("QUICK" if args.quick else "full", out, stamp()))

    def launch(doc, name, echo):
        if args.hosts == "netns":
            doc = on_netns_hosts(doc, os.getpid())
        path = os.path.join(out, "launch", name + ".yaml")
        write_yaml(path, doc, name)
        return runner.run([sys.executable, LAUNCHER, "--bin-dir", bin_dir, path],
                          os.path.join(out, "logs", name + ".log"), env, echo)

    def important(line):  # errors and warnings of any service, never the launcher's command lines
        return bool(re.search(r"\b(error|warning|failed)\b", line, re.IGNORECASE)) and not line.startswith("[launch] started")

    try:
        # Phase 1 ---------------------------------------------------------------------------------------
        iterations = None
        probe = None
        if args.policy:
            policy = os.path.abspath(args.policy)
            say("[experiment] phase 1 skipped: evaluating %s" % policy)
        else:
            policy = os.path.join(out, "trained_policy.yaml")
            for stale in ["trained_policy.yaml", "learner_checkpoint.yaml", "training.mcap"]:
                if os.path.exists(os.path.join(out, stale)):
                    os.remove(os.path.join(out, stale))  # a fresh training, never a resumed one
            say("[experiment] phase 1 (learning, kinematic sim, training path) started %s" % stamp())
            t0 = time.monotonic()
            echo = lambda line: ("learner: iteration" in line or "learner: converged" in line or "learner: prob" in line or
                                 "learner: stopped" in line or "learner: wrote" in line or important(line))
            code = launch(training_launch(out, mode, args.fleet), "phase1_training", echo)
            walls["phase 1 (learning)"] = time.monotonic() - t0
            if code != 0 or not os.path.isfile(policy):
                raise PhaseFailed("phase 1 failed (launcher exit %d): see %s" % (code, os.path.join(out, "logs", "phase1_training.log")))
            checkpoint = read_yaml(os.path.join(out, "learner_checkpoint.yaml"))
            iterations = checkpoint.get("iteration")
            with open(os.path.join(out, "logs", "phase1_training.log"), errors="replace") as log:
                found = re.search(r"learner: probe: the initial policy (.*)", log.read())
            probe = found.group(1).strip() if found else None
            say("[experiment] phase 1 done %s: %.1f s wall%s -> %s" % (
                stamp(), walls["phase 1 (learning)"], ", %s iterations" % iterations if iterations is not None else "", policy))

        # Phase 2 ---------------------------------------------------------------------------------------
        hil_path = os.path.join(DEPLOY, "paths", "hil.yaml")
        pose = initial_pose(hil_path)
        say("[experiment] phase 2 (evaluation, 6-DOF fixed wing, HIL path, %.0f s per controller) started %s" % (
            mode["duration"], stamp()))
        t_phase2 = time.monotonic()
        summaries = {}
        for kind in CONTROLLERS:
            t0 = time.monotonic()
            recording = os.path.join(out, kind + ".mcap")
            if os.path.exists(recording):
                os.remove(recording)
            code = launch(flight_launch(out, kind, policy, pose, mode["duration"]), "phase2_" + kind, important)
            walls["phase 2: " + kind] = time.monotonic() - t0
            summary = read_yaml(os.path.join(out, "logs", "%s_sim_summary.yaml" % kind))
            v = vehicle_summary(summary)
            summaries[kind] = summary
            if code != 0 or not os.path.isfile(recording):
                raise PhaseFailed("phase 2 (%s) failed (launcher exit %d): see %s" % (
                    kind, code, os.path.join(out, "logs", "phase2_%s.log" % kind)))
            crash = v.get("crash") if v.get("crashes") else None
            say("[experiment]   %-4s flown: %.1f s wall, %s steps (%s steps/s), %s lockstep timeouts, %s clipped, "
                "%s outside the airframe, min z %s m, %s -> %s" % (
                    kind, walls["phase 2: " + kind], summary.get("steps", "?"), summary.get("steps_per_second", "?"),
                    v.get("lockstep_timeouts", "?"), v.get("clipped_commands", "?"), v.get("unflyable_commands", "?"),
                    fmt(v.get("min_z")), "CRASHED at t = %s s" % fmt(crash.get("t")) if isinstance(crash, dict) else "not crashed",
                    recording))
        walls["phase 2 (evaluation)"] = time.monotonic() - t_phase2
        say("[experiment] phase 2 done %s: %.1f s wall" % (stamp(), walls["phase 2 (evaluation)"]))

        # Phase 3 and 4 ---------------------------------------------------------------------------------
        report_dir = os.path.join(out, "report")
        os.makedirs(report_dir, exist_ok=True)
        flight_policy = None
        if not args.no_flight_learning:
            flight_policy = os.path.join(out, "flight_policy.yaml")
            for stale in ["flight_policy.yaml", "flight_checkpoint.yaml"]:
                if os.path.exists(os.path.join(out, stale)):
                    os.remove(os.path.join(out, stale))
            say("[experiment] phase 3 (learning from flight: 6-DOF with the estimator, wind and gusts, HIL path) "
                "started %s" % stamp())
            t0 = time.monotonic()
            echo = lambda line: ("learner: iteration" in line or "learner: done" in line or important(line))
            code = launch(flight_learning_launch(out, mode), "phase3_flight_learning", echo)
            walls["phase 3 (learning from flight)"] = time.monotonic() - t0
            if code != 0 or not os.path.isfile(flight_policy):
                raise PhaseFailed("phase 3 failed (launcher exit %d): see %s" % (
                    code, os.path.join(out, "logs", "phase3_flight_learning.log")))
            say("[experiment] phase 3 done %s: %.1f s wall -> %s" % (
                stamp(), walls["phase 3 (learning from flight)"], flight_policy))
            say("[experiment] phase 4 (sweeps: the five controllers, irl flying the phase-3 policy, with the paper's "
                "VTP and with vtp: progress) started %s" % stamp())
            t0 = time.monotonic()
            for folder, label, settings in SWEEPS:
                sweep_dir = os.path.join(report_dir, folder)
                sweep_argv = [sys.executable, SWEEP, "--out", sweep_dir, "--bin-dir", bin_dir, "--policy", flight_policy,
                              "--gusts", "light"] + mode["sweep"]
                if settings:
                    sweep_argv += ["--controller-set", ";".join("%s:=%s" % kv for kv in sorted(settings.items()))]
                sweep_argv += ["--command", "deploy/experiments/sweep/run.py " + " ".join(
                    shlex.quote(a) for a in sweep_argv[2:] if a not in (bin_dir, "--bin-dir"))]
                say("[experiment]   sweep with %s -> %s" % (label, sweep_dir))
                code = runner.run(sweep_argv, os.path.join(out, "logs", "phase4_%s.log" % folder), env,
                                  lambda line: "flights" in line or important(line))
                if code != 0:
                    raise PhaseFailed("phase 4 failed (exit %d): see %s" % (
                        code, os.path.join(out, "logs", "phase4_%s.log" % folder)))
            walls["phase 4 (sweeps)"] = time.monotonic() - t0
            say("[experiment] phase 4 done %s: %.1f s wall -> %s" % (
                stamp(), walls["phase 4 (sweeps)"], ", ".join(os.path.join(report_dir, f, "report.md") for f, _, _ in SWEEPS)))

        # Report ----------------------------------------------------------------------------------------
        say("[experiment] report started %s" % stamp())
        t0 = time.monotonic()
        files = [os.path.join(out, k + ".mcap") for k in CONTROLLERS]
        labels = list(CONTROLLERS)
        if os.path.isfile(os.path.join(out, "training.mcap")):
            files.append(os.path.join(out, "training.mcap"))
            labels.append("training")
        report_argv = [os.path.join(bin_dir, "curvetrack-report")] + files
        for label in labels:
            report_argv += ["--label", label]
        report_argv += ["--out", report_dir, "--title",
                        "Paper experiment%s: IRL-trained policy vs PLOS, NLGL, BS, NPFG on the HIL path" % (
                            " (QUICK smoke run)" if args.quick else "")]
        code = runner.run(report_argv, os.path.join(out, "logs", "report.log"), env, important)
        walls["report"] = time.monotonic() - t0
        if code != 0:
            raise PhaseFailed("the report failed (exit %d): see %s" % (code, os.path.join(out, "logs", "report.log")))
        walls["total"] = time.monotonic() - t_all
        if os.path.isfile(policy):
            shutil.copyfile(policy, os.path.join(report_dir, "trained_policy.yaml"))
        if flight_policy and os.path.isfile(flight_policy):
            shutil.copyfile(flight_policy, os.path.join(report_dir, "flight_policy.yaml"))
        rows = read_metrics(os.path.join(report_dir, "metrics.csv"))
        write_readme(os.path.join(report_dir, "README.md"), args, command, started_utc, walls, iterations, probe,
                     pose, mode, summaries, rows, out, flight_policy)
        with open(os.path.join(out, "run.json"), "w") as f:  # the run's facts, machine-readable
            json.dump({"command": command, "started_utc": started_utc.isoformat(), "quick": args.quick,
                       "wall_s": walls, "iterations": iterations, "probe": probe, "initial_pose": pose, "hil": HIL,
                       "duration_s": mode["duration"]}, f, indent=2)
        say("[experiment] report done %s: %.1f s wall -> %s" % (stamp(), walls["report"], os.path.join(report_dir, "report.md")))
        for r in rows:
            say("[experiment]   %-4s cross-track RMSE %s m, heading RMSE %s rad, cost J %s, outside box %s" % (
                r.get("label"), r.get("cross_track_rmse_m"), r.get("heading_rmse_rad"), r.get("cost_J"),
                r.get("commands_outside_box")))
        if args.publish:
            publish(report_dir)
            say("[experiment] published to %s" % PUBLISH_DIR)
        say("[experiment] done %s: %.1f s wall in all" % (stamp(), walls["total"]))
        return 0
    except Stopped as e:
        say("[experiment] stopped on %s: every service was stopped; partial output in %s" % (e, out))
        return 128 + e.signum
    except PhaseFailed as e:
        sys.stderr.write("[experiment] error: %s\n" % e)
        return 1


def read_metrics(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = "%.1f" % os.getloadavg()[0] if hasattr(os, "getloadavg") else "?"
    return "%s, %d cores, %s (load average %s at the end)" % (platform.node() or "?", os.cpu_count() or 0, cpu, load)


def sweep_headline(report_dir, folder):
    """A sweep report's first table (y_e RMSE by wind speed), for the README."""
    try:
        with open(os.path.join(report_dir, folder, "report.md")) as f:
            text = f.read()
    except OSError:
        return []
    lines = text.split("\n")
    try:
        start = lines.index("## y_e RMSE [m] by wind speed")
    except ValueError:
        return []
    table = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        table.append(line)
    return table


def write_readme(path, args, command, started, walls, iterations, probe, pose, mode, summaries, rows, out,
                 flight_policy=None):
    quick = args.quick
    lines = []
    lines.append("# The paper experiment%s" % (" — QUICK smoke run (not the full experiment)" if quick else ""))
    lines.append("")
    if quick:
        lines.append("**This is a `--quick` run**: phase 1 stops after at most %d iterations of %d samples and "
                     "the flights last %.0f s — a smoke test of the pipeline, not the experiment's result." % (
                         mode["learner"]["max_iterations"], mode["learner"]["batch_size"], mode["duration"]))
        lines.append("")
    lines.append("Produced by `%s` on %s (UTC), machine: %s." % (command, started.strftime("%Y-%m-%d %H:%M"), machine()))
    lines.append("The metrics and figures are in [report.md](report.md) and [metrics.csv](metrics.csv) "
                 "(written by `curvetrack-report`); the learned policy is [trained_policy.yaml](trained_policy.yaml). "
                 "They name the recordings relative to the run's `report/` folder: the MCAP files stay in the "
                 "run's output folder (`--out`) and are not published.")
    lines.append("")
    lines.append("## Wall times")
    lines.append("| phase | wall [s] |")
    lines.append("|---|---|")
    for k, v in walls.items():
        lines.append("| %s | %.1f |" % (k, v))
    lines.append("")
    lines.append("## Settings")
    if args.policy:
        lines.append("* Phase 1 skipped: the irl controller flew `%s`." % args.policy)
    else:
        lines.append("* **Phase 1 (learning)**: `curvetrack-sim` kinematic model (46) in lockstep (dt 0.02 s, perfect "
                     "state) on `deploy/paths/training.yaml` (open, v_d = 19 m/s), box 14 <= u_v <= 24 m/s, "
                     "|u_w| <= 0.6 rad/s, Q = I, R = I (Table 1); controller `irl` (trig9 basis, T = 0.1 s) starting "
                     "from the LQR initial policy; %s; learner in training mode with `deploy/params/learner_training.yaml` "
                     "(least squares, ridge 1, fixed starts, episodes of 20 s from random errors |x_e|, |y_e| <= 50 m, "
                     "|psi_e| <= pi%s). Result: %s iterations." % (
                         ("fleet training: %d vehicles step together in the one sim, one controller process serves "
                          "them all, and they fly the episodes one vehicle would (the same policy as `--fleet 1`)" % args.fleet
                          if args.fleet > 1 else "one vehicle"),
                         (", QUICK overrides: %s" % ", ".join("%s %s" % kv for kv in sorted(
                             dict(mode["learner"], **mode["controller_training"]).items()))) if quick else
                         ", batch 2000, sample spacing 0.5 s, relative tolerance 0.01, at most 30 iterations",
                         iterations if iterations is not None else "?"))
        if probe:
            lines.append("* **Admissibility probe** (docs/algorithm.md section 7, before training): the initial LQR policy %s." % probe)
    vehicle = hil_vehicle()
    lines.append("* **Phase 2 (evaluation)**: `curvetrack-sim` 6-DOF fixed wing (successive-loop-closure autopilot) in "
                 "lockstep with the HIL vehicle of `deploy/params/airframe_hil.yaml` (the one "
                 "`deploy/launch/fly_fixed_wing.yaml` flies): box %g <= u_v <= %g m/s, |u_w| <= %g rad/s, and the "
                 "lighter airframe variant that can hold it (mass %g kg, airspeed_min %g m/s, airspeed_max %g m/s, "
                 "design airspeed %g m/s; the published 13.5 kg Aerosonde holds nothing below 16 m/s: docs/aircraft.md); "
                 "`curvetrack-estimator` (EKF on GNSS/IMU/airspeed), on `deploy/paths/hil.yaml` (Table 2, closed, "
                 "2913 m, v_d = 15 m/s); wind steady (%.1f, %.1f) m/s "
                 "(east, north) plus light Dryden gusts, seed %d; %.0f s of sim time per controller (one lap is 194 s)." % (
                     vehicle["box"]["v_min"], vehicle["box"]["v_max"], vehicle["box"]["w_max"], vehicle["mass"],
                     vehicle["airspeed_min"], vehicle["airspeed_max"], vehicle["design_airspeed"],
                     HIL["wind_steady"][0], HIL["wind_steady"][1], HIL["seed"], mode["duration"]))
    lines.append("* **Initial condition** (the same for every controller): pose x = %.1f m, y = %.1f m (ENU about WP 1), "
                 "psi = %.3f rad, airspeed %.0f m/s — %.0f m to the left of the path start (s = 0) along the path "
                 "normal, heading %.2f rad to the left of the path tangent (pointing away from the path)." % (
                     pose[0], pose[1], pose[2], pose[3], HIL["offset"], HIL["heading_error"]))
    lines.append("* **Controllers**: `irl` flies the phase-1 policy (fixed, no learning in flight); `plos`, `nlgl`, `bs` "
                 "are the baselines of docs/algorithm.md section 8 with their default gains, `npfg` PX4's nonlinear "
                 "path-following guidance (docs/method.md section 4). All five use the same "
                 "feed-forward and `heading_source: %s` (the error uses the estimator's ground-velocity direction, "
                 "as production trackers do in wind: docs/algorithm.md section 10)." % HIL["heading_source"])
    lines.append("")
    if flight_policy:
        lines.append("* **Phase 3 (learning from flight)**: deploy/launch/learn_flight.yaml's set-up (docs/method.md "
                     "section 4): the learner trains from the controller's samples on the 6-DOF airframe with the "
                     "estimator, episodes in seeded wind up to 3 m/s and light gusts, `deploy/params/learner_flight.yaml`"
                     "%s -> [flight_policy.yaml](flight_policy.yaml)." % (
                         " with QUICK overrides %s" % ", ".join("%s %s" % kv for kv in sorted(mode["flight_learner"].items()))
                         if quick else ""))
        lines.append("* **Phase 4 (sweeps)**: `deploy/experiments/sweep/run.py` flies the five controllers "
                     "(`deploy/params/controller_flight.yaml`, irl with the phase-3 policy) on the airframe of phase 2 "
                     "over `%s`, once with the paper's time-parameterised VTP ([sweep/report.md](sweep/report.md)) and "
                     "once with `vtp: progress`, the progress-adaptive target point that is beyond the paper "
                     "([sweep_progress/report.md](sweep_progress/report.md)); every row and the confidence intervals "
                     "are there." % " ".join(mode["sweep"]))
    lines.append("")
    for folder, label, _ in SWEEPS:
        headline = sweep_headline(os.path.dirname(path), folder)
        if headline:
            lines.append("## Sweep with %s: y_e RMSE after 20 s [m], mean ± 95 %% CI by wind speed (phase 4)" % label)
            lines += headline
            lines.append("")
    lines.append("## Per flight (sim run summaries)")
    lines.append("| controller | steps | steps/s | lockstep timeouts | sim clipped commands | outside the airframe | "
                 "min z [m] | crashed |")
    lines.append("|---|---|---|---|---|---|---|---|")
    for kind, s in summaries.items():
        v = vehicle_summary(s)
        crash = v.get("crash") if v.get("crashes") else None
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
            kind, s.get("steps", "?"), s.get("steps_per_second", "?"), v.get("lockstep_timeouts", "?"),
            v.get("clipped_commands", "?"), v.get("unflyable_commands", "?"), fmt(v.get("min_z")),
            "**yes**, at t = %s s" % fmt(crash.get("t")) if isinstance(crash, dict) else "no"))
    lines.append("")
    if rows:
        lines.append("## Headline metrics (from metrics.csv)")
        cols = [("cross_track_rmse_m", "y_e RMSE after 20 s [m]"), ("heading_rmse_rad", "psi_e RMSE after 20 s [rad]"),
                ("max_abs_cross_track_near_curvature_changes_m", "max \\|y_e\\| near curvature changes [m]"),
                ("cost_J", "cost J"), ("control_effort", "effort"), ("commands_outside_box", "commands outside box"),
                ("convergence_time_s", "convergence time [s]")]
        lines.append("| controller | " + " | ".join(c[1] for c in cols) + " |")
        lines.append("|---|" + "---|" * len(cols))
        for r in rows:
            lines.append("| %s | " % r.get("label") + " | ".join(fmt(r.get(c[0])) for c in cols) + " |")
        lines.append("")
    lines.append("Note: the first tracking samples (about 0.1 s, until the estimator's first GNSS fix) are computed "
                 "from the estimator's INITIALIZING state (zeros at the ENU origin, WP 1, which lies 19 m from the path "
                 "start), and the controller anchors its VTP at the path point nearest to that first state (s = 0 here).")
    lines.append("")
    shown = os.path.relpath(out, REPO) if out.startswith(REPO + os.sep) else out
    lines.append("Recordings (MCAP), logs and the generated launch files stayed in the run's output folder (`%s`)." % shown)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def fmt(v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return str(v) if v else "n/a"
    if math.isnan(x):
        return "n/a"
    if x == int(x) and abs(x) < 1e6:
        return str(int(x))
    return "%.3g" % x if abs(x) < 1000 else "%.0f" % x


def publish(report_dir):
    os.makedirs(PUBLISH_DIR, exist_ok=True)
    # Drop what an older run wrote (its figures may have other names); hand-written notes stay.
    generated = {"report.md", "README.md", "metrics.csv", "trained_policy.yaml", "flight_policy.yaml"}
    for name in os.listdir(PUBLISH_DIR):
        if name.endswith(".svg") or name in generated:
            os.remove(os.path.join(PUBLISH_DIR, name))
    for name in os.listdir(report_dir):
        src = os.path.join(report_dir, name)
        if os.path.isfile(src):
            shutil.copyfile(src, os.path.join(PUBLISH_DIR, name))
    for folder, _, _ in SWEEPS:
        if os.path.isdir(os.path.join(report_dir, folder)):
            target = os.path.join(PUBLISH_DIR, folder)
            shutil.rmtree(target, ignore_errors=True)
            shutil.copytree(os.path.join(report_dir, folder), target, ignore=shutil.ignore_patterns("logs"))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
