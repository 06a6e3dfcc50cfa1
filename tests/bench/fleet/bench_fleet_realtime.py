#!/usr/bin/env python3
"""N vehicles in real time: CPU, memory and the onboard loop's latency (docs/performance.md).

    tests/bench/fleet/bench_fleet_realtime.py [--build DIR] [--vehicles 1,2,5,10,20] [--seconds S]
        [--warmup S] [--dds-profile FILE] [--out DIR]

For each N: one curvetrack-sim in realtime at 50 Hz (the 6-DOF fixed wing with its sensors, the HIL
airframe and box: deploy/params/airframe_hil.yaml, as learning from flight flies it) serving
/uav1../uavN; per vehicle a planner (the HIL mission), an estimator and a controller
(deploy/params/controller_flight.yaml); one learner for all (deploy/params/learner_flight.yaml with
`vehicles` = the N namespaces: it flies its episodes on every vehicle); and a recorder of every
vehicle's state and control/command plus /uav1/sim/truth -- the instrument, listed apart.

The sim starts once every controller has its mission; the window opens --warmup seconds after the
sim flies (default 5 s + 1 s per vehicle: discovery among 3N + 3 participants takes tens of seconds
at N = 20 on a loaded machine). Over the --seconds of the window: CPU time (utime + stime of all
threads, /proc/PID/stat) and voluntary context switches (/proc/PID/task/*/status) of every
process, its RSS at the end (/proc/PID/status VmRSS); from the recording
(build/bench/bench_loop_latency) each state's write to its command's write (DDS source
timestamps); from the sim's run summary (realtime_loop, counted from --warmup s of sim time on) a
step's outputs written to the arrival at the sim of the command answering it, and the missed
control periods (steps a vehicle flew with an older command). The load average is printed with
each row: the machine may be shared, and the figures move with its load. Per run the logs, the
recording, the sim's summary and the latencies per vehicle stay in --out. Not run by ctest.
ROS_DOMAIN_ID picks the domain (default 14).
"""

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.stderr.write("bench_fleet_realtime.py: python3-yaml is required (apt-get install python3-yaml)\n")
    sys.exit(2)

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
PARAMS = os.path.join(REPO, "deploy", "params")
TICK = os.sysconf("SC_CLK_TCK")


def params(name):
    return os.path.join(PARAMS, name)


def cpu_seconds(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICK  # utime, stime (fields 14, 15)
    except OSError:
        return None


def wakeups(pid):
    """Voluntary context switches of all threads: the thread wake-ups (DDS receive, timers)."""
    total = 0
    try:
        for task in os.listdir("/proc/%d/task" % pid):
            try:
                with open("/proc/%d/task/%s/status" % (pid, task)) as f:
                    for line in f:
                        if line.startswith("voluntary_ctxt_switches:"):
                            total += int(line.split()[1])
            except OSError:
                pass
    except OSError:
        return None
    return total


def rss_mb(pid):
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def has_line(path, text):
    try:
        with open(path) as f:
            return text in f.read()
    except OSError:
        return False


def wait_for(condition, started, timeout, what):
    while not condition():
        if time.time() - started > timeout:
            raise RuntimeError("%s after %.0f s" % (what, timeout))
        time.sleep(0.2)


def write_params(path, node, values):
    with open(path, "w") as f:
        f.write("%s:\n  ros__parameters:\n" % node)
        for k, v in values.items():
            f.write("    %s: %s\n" % (k, v))


def read_yaml(text):
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError:
        return {}
    return doc if isinstance(doc, dict) else {}


class Fleet:
    def __init__(self, bin_dir, out, n, log, profile):
        self.bin, self.out, self.n, self.log, self.profile = bin_dir, out, n, log, profile
        self.procs = []  # (role, Popen)

    def start(self, role, executable, args):
        logf = open(os.path.join(self.out, "%s.log" % role.replace("/", "_")), "w")
        if self.profile:
            args = args + ["--dds-profile", self.profile]
        p = subprocess.Popen([os.path.join(self.bin, executable)] + args, stdout=logf, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL)
        self.procs.append((role, p))
        return p

    def stop(self, procs, timeout=20.0):
        for _, p in procs:
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        deadline = time.time() + timeout
        for role, p in procs:
            try:
                p.wait(max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                self.log("  %s did not stop on SIGINT: killed" % role)
                p.kill()
                p.wait()


def run_one(args, n, out):
    fleet_ns = ["/uav%d" % (i + 1) for i in range(n)]
    fleet_list = "[%s]" % ", ".join(fleet_ns)
    fleet = Fleet(args.bin_dir, out, n, lambda s: print(s, file=sys.stderr), args.dds_profile)
    mcap = os.path.join(out, "run.mcap")
    warmup, window = (args.warmup if args.warmup is not None else 5.0 + n), args.seconds
    write_params(os.path.join(out, "learner.yaml"), "learner",
                 {"vehicles": fleet_list, "output_policy": os.path.join(out, "policy.yaml"),
                  "checkpoint_file": "\"\"", "exit_when_done": "false"})
    write_params(os.path.join(out, "sim.yaml"), "sim",
                 {"mode": "realtime", "vehicles": fleet_list, "initial_poses": "[0.0, 0.0, 0.0, 15.0]",
                  "realtime_loop_from": warmup,
                  "summary_file": os.path.join(out, "sim_summary.yaml")})
    started = time.time()
    try:
        fleet.start("recorder", "curvetrack-recorder",
                    ["-o", mcap, "--allow", "/uav*/state,/uav*/control/command,/uav1/sim/truth"])
        for ns in fleet_ns:
            fleet.start("planner" + ns, "curvetrack-planner",
                        ["--ns", ns, "--params-file", params("planner_hil.yaml"), "--params-file",
                         params("airframe_hil.yaml")])
            fleet.start("estimator" + ns, "curvetrack-estimator",
                        ["--ns", ns, "--params-file", params("estimator.yaml")])
            fleet.start("controller" + ns, "curvetrack-controller",
                        ["--ns", ns, "--params-file", params("controller_flight.yaml")])
        fleet.start("learner", "curvetrack-learner",
                    ["--params-file", params("learner_flight.yaml"), "--params-file", os.path.join(out, "learner.yaml")])
        # Discovery among 3N + 3 participants takes tens of seconds at N = 20 on a loaded machine:
        # the sim starts once every controller has its mission, the window opens once the sim has
        # flown --warmup seconds (realtime: it flies from its start, whoever listens).
        logs = [os.path.join(out, "controller_uav%d.log" % (i + 1)) for i in range(n)]
        wait_for(lambda: all(has_line(f, "curvetrack-controller: path ") for f in logs), started, args.ready_timeout,
                 "N = %d: not every controller had its mission (logs: %s)" % (n, out))
        fleet.start("sim", "curvetrack-sim",
                    ["--ns", "/uav1", "--params-file", params("airframe_hil.yaml"), "--params-file",
                     params("sim_flight_training.yaml"), "--params-file", os.path.join(out, "sim.yaml")])
        wait_for(lambda: has_line(os.path.join(out, "sim.log"), "curvetrack-sim: running "), started,
                 args.ready_timeout, "N = %d: the sim did not start (%s/sim.log)" % (n, out))
        ready = time.time() - started
        time.sleep(warmup)
        load0 = loadavg()
        t0 = time.time_ns()
        cpu0 = {role: cpu_seconds(p.pid) for role, p in fleet.procs}
        wake0 = {role: wakeups(p.pid) for role, p in fleet.procs}
        time.sleep(window)
        t1 = time.time_ns()
        cpu1 = {role: cpu_seconds(p.pid) for role, p in fleet.procs}
        wake1 = {role: wakeups(p.pid) for role, p in fleet.procs}
        rss = {role: rss_mb(p.pid) for role, p in fleet.procs}
        load1 = loadavg()
        time.sleep(1.0)  # the answers to the window's last states reach the recorder
        # The sim first: its figures end with the loop whole (a controller stopped first would miss periods).
        fleet.stop([rp for rp in fleet.procs if rp[0] == "sim"])
        fleet.stop([rp for rp in fleet.procs if rp[0] not in ("sim", "recorder")])
        fleet.stop([rp for rp in fleet.procs if rp[0] == "recorder"])
    finally:
        fleet.stop(fleet.procs, timeout=5.0)
    wall = (t1 - t0) * 1e-9
    cpu = {}
    for role in cpu0:
        if cpu0[role] is None or cpu1[role] is None:
            fleet.log("  %s exited during the window (see %s)" % (role, out))
            cpu[role] = float("nan")
        else:
            cpu[role] = 100.0 * (cpu1[role] - cpu0[role]) / wall
    steps = wall * 50.0  # 50 Hz
    wake = {role: (wake1[role] - wake0[role]) / steps if wake0[role] is not None and wake1[role] is not None
            else float("nan") for role in wake0}
    with open(os.path.join(out, "window.yaml"), "w") as f:
        f.write("from: %d\nto: %d\nready: %.1f\nload: [%.2f, %.2f]\n" % (t0, t1, ready, load0, load1))
    analyse = [os.path.join(args.build, "bench", "bench_loop_latency"), mcap, "--from", str(t0), "--to", str(t1)]
    latency = subprocess.run(analyse, capture_output=True, text=True)
    if latency.returncode != 0 and "truncated" in latency.stderr:
        # The recorder died before closing the file (seen at N = 20: a Fast DDS 2.9 assertion in a
        # participant's lease check while 60 participants leave): its complete chunks are kept.
        fleet.log("  the recording was not closed (recorder.log); recovered: " + latency.stderr.strip())
        subprocess.run([os.path.join(args.bin_dir, "curvetrack-recorder"), "--recover", mcap], capture_output=True)
        latency = subprocess.run(analyse, capture_output=True, text=True)
    with open(os.path.join(out, "latency.yaml"), "w") as f:
        f.write(latency.stdout + latency.stderr)
    lat = read_yaml(latency.stdout)
    try:
        with open(os.path.join(out, "sim_summary.yaml")) as f:
            summary = read_yaml(f.read())
    except OSError:
        summary = {}
    return {"n": n, "wake": wake, "warmup": warmup, "ready": ready, "load": (load0, load1), "cpu": cpu, "rss": rss, "lat": lat, "summary": summary}


def group(values, prefix):
    v = [x for k, x in values.items() if k.startswith(prefix) and x is not None and x == x]
    return (sum(v) / len(v), max(v), sum(v)) if v else (float("nan"),) * 3


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def count(v):
    v = num(v)
    return "?" if v != v else "%d" % v


def print_table(rows, window):
    print("""
CPU: % of one core over the window; per process the mean / max of the N; total: every process but
  the recorder (the instrument). RSS [MB]: VmRSS at the window's end; per process the mean; total:
  every process but the recorder.
state->cmd [ms]: a state's write (estimator) -> its command's write (controller), DDS source
  timestamps of the window's states in the recording.
at sim [ms]: the sim's realtime_loop: a step's outputs written -> the first command answering it
  arrives at the sim (DDS reception timestamp), from --warmup s of sim time on (the window and 1 s).
missed: the sim's missed_periods (steps a vehicle flew with an older command) / vehicle-steps.
sim late: the window's steps the sim wrote more than a period behind its schedule (/uav1/sim/truth).
wake-ups: voluntary context switches (all threads) per 20 ms step: sim; estimator, controller (mean).
ready: start -> every controller has its mission and the sim flies [s].""")
    head = ("N", "load avg", "ready", "sim", "learner", "estimator", "controller", "planner", "total", "per vehicle",
            "recorder", "state->cmd p50", "p99", "at sim p50", "p99", "max", "missed", "sim late",
            "wake-ups sim / est / ctl", "RSS sim",
            "RSS est", "RSS ctl", "RSS total")
    print("| " + " | ".join(head) + " |")
    print("|" + "|".join("---" for _ in head) + "|")
    for r in rows:
        c, m, lat, summary = r["cpu"], r["rss"], r["lat"], r["summary"]
        est, ctl, pln = group(c, "estimator"), group(c, "controller"), group(c, "planner")
        total = sum(x for k, x in c.items() if k != "recorder" and x == x)
        written = lat.get("state_to_command_written") or {}
        loop = summary.get("realtime_loop") or {}
        at_sim = loop.get("latency_ms") or {}
        rss_total = sum(x for k, x in m.items() if k != "recorder" and x is not None)
        print("| " + " | ".join([
            str(r["n"]), "%.1f-%.1f" % r["load"], "%.0f" % r["ready"], "%.1f" % c.get("sim", float("nan")),
            "%.1f" % c.get("learner", float("nan")), "%.1f / %.1f" % est[:2], "%.1f / %.1f" % ctl[:2],
            "%.1f / %.1f" % pln[:2], "%.0f" % total, "%.1f" % (total / r["n"]),
            "%.1f" % c.get("recorder", float("nan")),
            "%.2f" % num(written.get("p50")), "%.2f" % num(written.get("p99")),
            "%.2f" % num(at_sim.get("p50")), "%.2f" % num(at_sim.get("p99")), "%.1f" % num(at_sim.get("max")),
            "%s/%s" % (count(loop.get("missed_periods")), count((num(summary.get("steps")) - 50 * r["warmup"]) * r["n"])),
            count(lat.get("sim_late_steps")),
            "%.0f / %.1f / %.1f" % (r["wake"].get("sim", float("nan")), group(r["wake"], "estimator")[0],
                                    group(r["wake"], "controller")[0]),
            "%.0f" % num(m.get("sim")), "%.0f" % group(m, "estimator")[0], "%.0f" % group(m, "controller")[0],
            "%.0f" % rss_total]) + " |")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="build folder (bin/ and bench/)")
    ap.add_argument("--vehicles", default="1,2,5,10,20", help="the N to fly, comma-separated")
    ap.add_argument("--seconds", type=float, default=15.0, help="measured window [s of wall time]")
    ap.add_argument("--warmup", type=float, default=None, help="flight before the window [s] (default 5 + 1 per vehicle)")
    ap.add_argument("--ready-timeout", type=float, default=180.0,
                    help="give up when not every controller has its mission after this long [s]")
    ap.add_argument("--dds-profile", help="Fast DDS XML profile of every process (default: the built-in localhost one)")
    ap.add_argument("--out", help="keep the logs, recordings and figures here (default: a temporary folder, removed)")
    args = ap.parse_args(argv)
    args.bin_dir = os.path.join(args.build, "bin")
    try:
        ns = [int(x) for x in args.vehicles.split(",")]
    except ValueError:
        ap.error("--vehicles: expected integers, e.g. 1,2,5")
    if any(n < 1 or n > 64 for n in ns):
        ap.error("--vehicles: 1 to 64 each")
    for exe in ("bin/curvetrack-sim", "bench/bench_loop_latency"):
        if not os.path.isfile(os.path.join(args.build, exe)):
            ap.error("%s missing in %s (cmake --build %s --target %s)" % (exe, args.build, args.build, os.path.basename(exe)))
    os.environ.setdefault("ROS_DOMAIN_ID", "14")
    base = args.out or tempfile.mkdtemp(prefix="bench_fleet_")
    rows = []
    for n in ns:
        out = os.path.join(base, "n%d" % n)
        os.makedirs(out, exist_ok=True)
        print("N = %d ... (load average %.1f)" % (n, loadavg()), file=sys.stderr, flush=True)
        rows.append(run_one(args, n, out))
    print("ROS_DOMAIN_ID %s, profile %s, window %.0f s after %s s of flight, %s" %
          (os.environ["ROS_DOMAIN_ID"], args.dds_profile or "built-in localhost", args.seconds,
           args.warmup if args.warmup is not None else "5 + N",
           time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())))
    print_table(rows, args.seconds)
    if not args.out:
        subprocess.run(["rm", "-rf", base])
    else:
        print("\nper run: %s/nN/{latency.yaml,sim_summary.yaml,*.log}" % base)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
