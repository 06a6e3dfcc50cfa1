#!/usr/bin/env python3
"""A sweep: chosen controllers over a grid of conditions, one CSV row per (controller, condition).

    deploy/experiments/sweep/run.py --out DIR [--controllers irl,plos,nlgl,bs,npfg] [--policy FILE]
        [--winds 'E,N;E,N;...' | --wind-speeds 0,3,6 --wind-directions 4] [--gusts none|light|moderate]
        [--seeds 1,2,...] [--starts 'OFFSET,HEADING;...'] [--paths FILE,...] [--duration S]
        [--sim-params FILE] [--controller-params FILE] [--controller-set 'KEY:=VALUE;...'] [--jobs N]
        [--bin-dir DIR]

Every row is one flight of `curvetrack-offline fly` (the services' own sim, estimator and controller
logic in one process, in the lockstep order: docs/method.md section 4), so a row is reproducible
from its CSV fields alone. Conditions:
  wind     steady wind [m/s] east,north: --winds lists vectors; --wind-speeds with --wind-directions D
           flies each speed from D directions (0, 360/D, ... degrees from east, counter-clockwise;
           a speed of 0 once). Default: 0 m/s and 3 m/s from 4 directions.
  gusts    Dryden gust intensity (none, light, moderate) and --seeds, the gust seed of each row.
  start    initial error: OFFSET [m] left of the path start along its normal, HEADING [rad] added
           to the path tangent. Default 30,0.5 (the paper experiment's start).
  path     a path file of deploy/paths/ (the planner's format; closed paths fly laps).
Output in --out: sweep.csv (one row per flight), report.md (mean and 95 % confidence interval per
controller and wind speed, and per wind vector; the figures below), y_e_vs_wind.svg,
path_distance_vs_wind.svg, y_e_box_over_seeds.svg (with python3-matplotlib), logs/ (a failed
flight's output), and README.md (the command and the settings).

Exit codes: 0 every flight ran, 1 a flight failed, 2 bad input (the option is named), 130/143 stopped.
Python 3 standard library (+ python3-matplotlib for the figures).
"""

import argparse
import concurrent.futures
import csv
import datetime
import math
import os
import shlex
import signal
import statistics
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.realpath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
DEPLOY = os.path.join(REPO, "deploy")
KNOWN_CONTROLLERS = ["irl", "plos", "nlgl", "bs", "npfg"]
GUSTS = ["none", "light", "moderate"]
# What `curvetrack-offline fly` prints, in the order of the CSV (services/offline/flight_metrics.hpp).
METRICS = ["y_e_rmse_20", "psi_e_rmse_20", "max_abs_y_e_20", "path_distance_rmse_20", "x_e_rmse_20",
           "u_w_saturated_fraction_20", "u_w_total_variation_per_s", "cost_J", "commands_outside_box",
           "converge_time", "min_z"]
CONDITION_COLUMNS = ["controller", "wind_e", "wind_n", "wind_speed", "gusts", "seed", "path", "start_offset",
                     "start_heading"]
COLUMNS = CONDITION_COLUMNS + METRICS


class BadInput(Exception):
    """A bad option value; the message names the option."""


def numbers(option, text, count=None):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise BadInput(f"{option}: expected comma-separated numbers, got '{text}'") from None
    if count is not None and len(values) != count:
        raise BadInput(f"{option}: expected {count} numbers separated by ',', got '{text}'")
    if not all(math.isfinite(v) for v in values):
        raise BadInput(f"{option}: every value must be finite, got '{text}'")
    return values


def parse_controllers(text):
    kinds = [k.strip() for k in text.split(",") if k.strip()]
    if not kinds:
        raise BadInput("--controllers: empty list")
    for k in kinds:
        if k not in KNOWN_CONTROLLERS:
            raise BadInput(f"--controllers: unknown controller '{k}' (known: {', '.join(KNOWN_CONTROLLERS)})")
    if len(set(kinds)) != len(kinds):
        raise BadInput(f"--controllers: a controller is listed twice in '{text}'")
    return kinds


def parse_winds(args):
    if args.winds is not None:
        if args.wind_speeds is not None:
            raise BadInput("--winds: give either --winds or --wind-speeds, not both")
        winds = [tuple(numbers("--winds", w.strip(), 2)) for w in args.winds.split(";") if w.strip()]
        if not winds:
            raise BadInput("--winds: empty list")
        return winds
    speeds = numbers("--wind-speeds", args.wind_speeds if args.wind_speeds is not None else "0,3")
    if any(s < 0 for s in speeds):
        raise BadInput(f"--wind-speeds: a speed must be >= 0, got '{args.wind_speeds}'")
    if args.wind_directions < 1:
        raise BadInput(f"--wind-directions: must be >= 1, got {args.wind_directions}")
    winds = []
    for s in speeds:
        headings = [0.0] if s == 0 else [2 * math.pi * k / args.wind_directions for k in range(args.wind_directions)]
        for a in headings:
            # Rounded so that the CSV says 3,0 and not 3,1.8e-16 (and the flight gets what the row says).
            winds.append((round(s * math.cos(a), 6) + 0.0, round(s * math.sin(a), 6) + 0.0))
    return winds


def parse_seeds(text):
    seeds = []
    for v in text.split(","):
        try:
            seed = int(v)
        except ValueError:
            raise BadInput(f"--seeds: expected comma-separated non-negative integers, got '{text}'") from None
        if seed < 0:
            raise BadInput(f"--seeds: a seed must be >= 0, got '{v}'")
        seeds.append(seed)
    return seeds


def existing_file(option, path):
    if not os.path.isfile(path):
        raise BadInput(f"{option}: no such file '{path}'")
    return os.path.abspath(path)


def find_bin_dir(arg):
    if arg:
        if not os.path.isfile(os.path.join(arg, "curvetrack-offline")):
            raise BadInput(f"--bin-dir: no curvetrack-offline in '{arg}'")
        return os.path.abspath(arg)
    for d in [os.environ.get("CURVETRACK_BIN_DIR"), os.path.join(REPO, "build", "bin")]:
        if d and os.path.isfile(os.path.join(d, "curvetrack-offline")):
            return os.path.abspath(d)
    raise BadInput("--bin-dir: curvetrack-offline not found in $CURVETRACK_BIN_DIR or build/bin (build first, "
                   "or give --bin-dir)")


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="sweep", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="output folder (created)")
    parser.add_argument("--controllers", default=",".join(KNOWN_CONTROLLERS), help="comma-separated kinds")
    parser.add_argument("--policy", default=os.path.join(DEPLOY, "policies", "flight.yaml"),
                        help="the irl policy (default: deploy/policies/flight.yaml)")
    parser.add_argument("--winds", help="steady winds 'E,N;E,N;...' [m/s]")
    parser.add_argument("--wind-speeds", help="wind speeds [m/s], each from --wind-directions directions")
    parser.add_argument("--wind-directions", type=int, default=4, help="directions per non-zero speed (default 4)")
    parser.add_argument("--gusts", default="light", help="none, light or moderate (default light)")
    parser.add_argument("--seeds", default="1,2,3", help="gust seeds (default 1,2,3)")
    parser.add_argument("--starts", default="30,0.5", help="initial errors 'OFFSET,HEADING;...' [m, rad]")
    parser.add_argument("--paths", default=os.path.join(DEPLOY, "paths", "hil.yaml"), help="path files, comma-separated")
    parser.add_argument("--duration", type=float, default=200.0, help="flight duration [s] (default 200)")
    parser.add_argument("--sim-params", default=os.path.join(DEPLOY, "params", "airframe_hil.yaml"),
                        help="the sim's parameters (default: deploy/params/airframe_hil.yaml, the HIL box and the 5 kg "
                             "airframe that holds it, as the paper experiment's phase 2)")
    parser.add_argument("--controller-params", default=os.path.join(DEPLOY, "params", "controller_flight.yaml"),
                        help="the controller's parameters, for every kind (default: deploy/params/controller_flight.yaml)")
    parser.add_argument("--controller-set", default="",
                        help="key:=value overrides of the controller parameters, ';'-separated (e.g. 'vtp:=progress')")
    parser.add_argument("--box", default="10,18,0.6", help="u_v_min,u_v_max,u_w_max (default 10,18,0.6: the HIL box)")
    parser.add_argument("--vd", type=float, default=15.0, help="VTP speed v_d [m/s] (default 15)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="flights in parallel (default: cores)")
    parser.add_argument("--bin-dir", help="executables (default: $CURVETRACK_BIN_DIR, else build/bin)")
    parser.add_argument("--no-figures", action="store_true", help="skip the SVG figures")
    parser.add_argument("--command", help=argparse.SUPPRESS)  # the user's command line, for the README
    args = parser.parse_args(argv)
    try:
        args.controller_list = parse_controllers(args.controllers)
        args.wind_list = parse_winds(args)
        if args.gusts not in GUSTS:
            raise BadInput(f"--gusts: expected none, light or moderate, got '{args.gusts}'")
        args.seed_list = parse_seeds(args.seeds)
        args.start_list = [tuple(numbers("--starts", s.strip(), 2)) for s in args.starts.split(";") if s.strip()]
        if not args.start_list:
            raise BadInput("--starts: empty list")
        args.path_list = [existing_file("--paths", p.strip()) for p in args.paths.split(",") if p.strip()]
        if not args.path_list:
            raise BadInput("--paths: empty list")
        if "irl" in args.controller_list:
            args.policy = existing_file("--policy", args.policy)
        args.sim_params = existing_file("--sim-params", args.sim_params)
        args.controller_params = existing_file("--controller-params", args.controller_params)
        box = numbers("--box", args.box, 3)
        if not (0 < box[0] < box[1] and box[2] > 0):
            raise BadInput(f"--box: expected 0 < u_v_min < u_v_max and u_w_max > 0, got '{args.box}'")
        if not (math.isfinite(args.duration) and args.duration > 20.0):
            raise BadInput(f"--duration: must be more than 20 s (the metrics start at 20 s), got {args.duration}")
        if not (math.isfinite(args.vd) and args.vd > 0):
            raise BadInput(f"--vd: must be > 0, got {args.vd}")
        if args.jobs < 1:
            raise BadInput(f"--jobs: must be >= 1, got {args.jobs}")
        args.bin_dir = find_bin_dir(args.bin_dir)
    except BadInput as e:
        parser.error(str(e))  # exit code 2, "sweep: error: --option: ..."
    return args


def rows_of(args):
    """Every (controller, condition) of the grid, in the CSV's order."""
    for path in args.path_list:
        for start in args.start_list:
            for wind in args.wind_list:
                for seed in args.seed_list:
                    for kind in args.controller_list:
                        yield {"controller": kind, "wind_e": wind[0], "wind_n": wind[1],
                               "wind_speed": round(math.hypot(*wind), 3), "gusts": args.gusts, "seed": seed,
                               "path": os.path.relpath(path, REPO) if path.startswith(REPO + os.sep) else path,
                               "start_offset": start[0], "start_heading": start[1], "_path": path}


def fly_command(args, row):
    argv = [os.path.join(args.bin_dir, "curvetrack-offline"), "fly", "--path", row["_path"],
            "--sim-params", args.sim_params, "--controller-params", args.controller_params,
            "--controller", row["controller"], "--box", args.box, "--vd", repr(args.vd),
            "--wind", f"{row['wind_e']!r},{row['wind_n']!r}", "--gusts", row["gusts"], "--seed", str(row["seed"]),
            "--duration", repr(args.duration), "--start", f"{row['start_offset']!r},{row['start_heading']!r}"]
    if args.controller_set:
        argv += ["--controller-set", args.controller_set]
    if row["controller"] == "irl":
        argv += ["--policy", args.policy]
    return argv


def parse_fly_output(text):
    values = {}
    for line in text.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] in METRICS:
            values[parts[0]] = float(parts[1])
    missing = [m for m in METRICS if m not in values]
    if missing:
        raise ValueError("fly printed no " + ", ".join(missing))
    return values


class Sweep:
    """Runs the flights, a few at a time; SIGINT/SIGTERM stop the running ones and the sweep."""

    def __init__(self, args):
        self.args = args
        self.stop_signal = 0
        self.children = set()
        self.lock = threading.Lock()
        signal.signal(signal.SIGINT, self.on_signal)
        signal.signal(signal.SIGTERM, self.on_signal)

    def on_signal(self, signum, _frame):
        self.stop_signal = self.stop_signal or signum
        with self.lock:
            for child in list(self.children):
                if child.poll() is None:
                    child.send_signal(signal.SIGTERM)

    def fly(self, index, row):
        if self.stop_signal:
            return index, None, "stopped"
        argv = fly_command(self.args, row)
        child = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        with self.lock:
            self.children.add(child)
        out, _ = child.communicate()
        with self.lock:
            self.children.discard(child)
        if child.returncode != 0:
            return index, None, f"exit code {child.returncode}\n$ {shlex.join(argv)}\n{out}"
        try:
            return index, parse_fly_output(out), None
        except ValueError as e:
            return index, None, f"{e}\n$ {shlex.join(argv)}\n{out}"

    def run(self, rows):
        results = [None] * len(rows)
        failures = []
        started = time.monotonic()
        done = 0
        with concurrent.futures.ThreadPoolExecutor(max_workers=self.args.jobs) as pool:
            futures = [pool.submit(self.fly, i, r) for i, r in enumerate(rows)]
            for future in concurrent.futures.as_completed(futures):
                index, values, error = future.result()
                done += 1
                if error is not None and error != "stopped":
                    failures.append((index, error))
                    log = os.path.join(self.args.out, "logs", f"row{index:04d}.log")
                    os.makedirs(os.path.dirname(log), exist_ok=True)
                    with open(log, "w") as f:
                        f.write(error)
                    say(f"row {index} ({describe(rows[index])}) failed: {error.splitlines()[0]} (log: {log})")
                results[index] = values
                elapsed = time.monotonic() - started
                eta = elapsed / done * (len(rows) - done)
                if done == len(rows) or done % max(1, len(rows) // 20) == 0:
                    say(f"{done}/{len(rows)} flights, {elapsed:.0f} s, ETA {eta:.0f} s")
        return results, failures


def describe(row):
    return (f"{row['controller']}, wind {fmt(row['wind_e'])},{fmt(row['wind_n'])}, {row['gusts']} gusts seed "
            f"{row['seed']}, start {fmt(row['start_offset'])},{fmt(row['start_heading'])}, {row['path']}")


def say(text):
    print(f"[sweep] {text}", flush=True)


def fmt(v, digits=3):
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return f"{v:.{digits}g}" if abs(v) < 1e4 else f"{v:.4g}"
    return str(v)


def write_csv(path, rows, results):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row, values in zip(rows, results):
            if values is None:
                continue
            out = dict(row)
            for m in METRICS:
                v = values[m]
                out[m] = int(v) if m == "commands_outside_box" else v
            writer.writerow(out)


# Two-sided 95 % Student t quantiles for n - 1 degrees of freedom (n = 2..30); beyond, the normal's.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
       2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045]


def mean_ci(values):
    """Mean and the half-width of its 95 % confidence interval (Student t); NaNs (never converged) are left out."""
    v = [x for x in values if not math.isnan(x)]
    if not v:
        return math.nan, math.nan, 0
    if len(v) == 1:
        return v[0], math.nan, 1
    t = T95[len(v) - 2] if len(v) - 2 < len(T95) else 1.960
    return statistics.fmean(v), t * statistics.stdev(v) / math.sqrt(len(v)), len(v)


def group(rows, results, key):
    groups = {}
    for row, values in zip(rows, results):
        if values is not None:
            groups.setdefault(key(row), []).append((row, values))
    return groups


REPORTED = [("y_e_rmse_20", "y_e RMSE [m]"), ("psi_e_rmse_20", "ψ_e RMSE [rad]"),
            ("path_distance_rmse_20", "path distance RMSE [m]"), ("x_e_rmse_20", "x_e RMSE [m]"),
            ("u_w_saturated_fraction_20", "u_w saturated"), ("u_w_total_variation_per_s", "u_w TV [rad/s²]"),
            ("cost_J", "J"), ("converge_time", "converge time [s]")]


def ci_text(values, digits=3):
    m, h, n = mean_ci(values)
    if n == 0:
        return "never"
    text = fmt(m, digits) if math.isnan(h) else f"{fmt(m, digits)} ± {fmt(h, 2)}"
    return text + (f" ({n}/{len(values)})" if n < len(values) else "")


def write_report(args, rows, results, failures, wall, figures):
    lines = ["# Sweep report", "",
             f"{sum(r is not None for r in results)} flights of {len(rows)} ({len(failures)} failed), "
             f"{wall:.0f} s wall with {args.jobs} in parallel. Command and settings: [README.md](README.md); "
             "every row: [sweep.csv](sweep.csv).", "",
             "Each cell: mean ± half-width of the 95 % confidence interval (Student t) over the flights of that "
             "controller and wind speed (every direction, seed, start and path); `(k/n)` where only k of n "
             "flights converged (converge time). Metrics over t ≥ 20 s (services/offline/flight_metrics.hpp).", ""]
    controllers = args.controller_list
    by_speed = group(rows, results, lambda r: (r["wind_speed"], r["controller"]))
    speeds = sorted({r["wind_speed"] for r in rows})
    for metric, title in REPORTED:
        lines += [f"## {title} by wind speed", "", "| wind [m/s] | " + " | ".join(controllers) + " |",
                  "|---|" + "---|" * len(controllers)]
        for s in speeds:
            cells = []
            means = {}
            for k in controllers:
                vals = [v[metric] for _, v in by_speed.get((s, k), [])]
                means[k] = mean_ci(vals)[0]
                cells.append(ci_text(vals))
            finite = {k: m for k, m in means.items() if not math.isnan(m)}
            if finite and metric not in ("cost_J",):
                best = min(finite, key=finite.get)
                cells[controllers.index(best)] = f"**{cells[controllers.index(best)]}**"
            lines.append(f"| {fmt(s)} | " + " | ".join(cells) + " |")
        lines.append("")
    by_vector = group(rows, results, lambda r: ((r["wind_e"], r["wind_n"]), r["controller"]))
    vectors = sorted({(r["wind_e"], r["wind_n"]) for r in rows}, key=lambda w: (math.hypot(*w), w))
    lines += ["## y_e RMSE [m] by wind vector (east, north)", "", "| wind | " + " | ".join(controllers) + " |",
              "|---|" + "---|" * len(controllers)]
    for w in vectors:
        cells = [ci_text([v["y_e_rmse_20"] for _, v in by_vector.get((w, k), [])]) for k in controllers]
        lines.append(f"| {fmt(w[0])}, {fmt(w[1])} | " + " | ".join(cells) + " |")
    outside = {k: sum(int(v["commands_outside_box"]) for s in speeds for _, v in by_speed.get((s, k), []))
               for k in controllers}
    lines += ["", "Commands outside the box, all flights: " +
              ", ".join(f"{k} {outside[k]}" for k in controllers) + ".", ""]
    if figures:
        lines += ["## Figures", ""] + [f"![{name}]({name})" for name in figures] + [""]
    if failures:
        lines += ["## Failed flights", ""] + [f"* row {i}: {describe(rows[i])} — {e.splitlines()[0]} "
                                              f"(logs/row{i:04d}.log)" for i, e in failures] + [""]
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write("\n".join(lines))


def write_figures(args, rows, results):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        say("python3-matplotlib is not installed: no figures (apt-get install python3-matplotlib)")
        return []
    plt.rcParams["svg.hashsalt"] = "curvetrack"  # the same SVG for the same data
    plt.rcParams["svg.fonttype"] = "none"
    controllers = args.controller_list
    by_speed = group(rows, results, lambda r: (r["wind_speed"], r["controller"]))
    speeds = sorted({r["wind_speed"] for r in rows})
    written = []
    for metric, label, name in [("y_e_rmse_20", "y_e RMSE after 20 s [m]", "y_e_vs_wind.svg"),
                                ("path_distance_rmse_20", "path distance RMSE after 20 s [m]",
                                 "path_distance_vs_wind.svg")]:
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        for i, k in enumerate(controllers):
            stats = [mean_ci([v[metric] for _, v in by_speed.get((s, k), [])]) for s in speeds]
            offset = (i - (len(controllers) - 1) / 2) * 0.06  # side by side, so the bars don't hide each other
            ax.errorbar([s + offset for s in speeds], [m for m, _, _ in stats],
                        yerr=[0.0 if math.isnan(h) else h for _, h, _ in stats], marker="o", capsize=3, label=k)
        ax.set_xlabel("steady wind speed [m/s]")
        ax.set_ylabel(label)
        ax.set_title("mean and 95 % CI over directions, seeds, starts and paths")
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, name), metadata={"Date": None})
        plt.close(fig)
        written.append(name)
    fig, axes = plt.subplots(1, len(speeds), figsize=(3.2 * len(speeds), 4.0), squeeze=False, sharey=False)
    for ax, s in zip(axes[0], speeds):
        data = [[v["y_e_rmse_20"] for _, v in by_speed.get((s, k), [])] for k in controllers]
        ax.boxplot(data, labels=controllers)
        ax.set_title(f"wind {fmt(s)} m/s")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0][0].set_ylabel("y_e RMSE after 20 s [m]")
    fig.suptitle("over seeds (and directions, starts, paths)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "y_e_box_over_seeds.svg"), metadata={"Date": None})
    plt.close(fig)
    written.append("y_e_box_over_seeds.svg")
    return written


def write_readme(args, rows, wall, command):
    rel = lambda p: os.path.relpath(p, REPO) if p.startswith(REPO + os.sep) else p  # noqa: E731
    command = command.replace(REPO + os.sep, "")  # a published README names the repository's files, not this machine's
    text = f"""# Sweep

Made with (from the repository root):

    {command}

on {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}: {len(rows)} flights,
{wall:.0f} s wall, {args.jobs} in parallel.

* controllers: {', '.join(args.controller_list)}; irl flies `{rel(args.policy)}`
* controller parameters (every kind): `{rel(args.controller_params)}`{(' with `' + args.controller_set + '`') if args.controller_set else ''}; sim: `{rel(args.sim_params)}`
* box u_v in [{args.box.split(',')[0]}, {args.box.split(',')[1]}] m/s, |u_w| <= {args.box.split(',')[2]} rad/s; v_d {args.vd} m/s
* winds (east, north) [m/s]: {'; '.join(f'{fmt(w[0])},{fmt(w[1])}' for w in args.wind_list)}
* gusts: {args.gusts}, seeds {', '.join(map(str, args.seed_list))}
* starts (offset m, heading rad): {'; '.join(f'{fmt(s[0])},{fmt(s[1])}' for s in args.start_list)}
* paths: {', '.join(rel(p) for p in args.path_list)}; {args.duration} s flights

One row of sweep.csv is one `curvetrack-offline fly` (its --help lists the options); the row's fields
give its command line.
"""
    with open(os.path.join(args.out, "README.md"), "w") as f:
        f.write(text)


def main(argv):
    args = parse_args(argv)
    command = args.command or "deploy/experiments/sweep/run.py " + shlex.join(argv)
    os.makedirs(args.out, exist_ok=True)
    args.out = os.path.abspath(args.out)
    rows = list(rows_of(args))
    say(f"{len(rows)} flights ({len(args.controller_list)} controllers x {len(rows) // len(args.controller_list)} "
        f"conditions), {args.jobs} at a time -> {args.out}")
    started = time.monotonic()
    sweep = Sweep(args)
    results, failures = sweep.run(rows)
    wall = time.monotonic() - started
    write_csv(os.path.join(args.out, "sweep.csv"), rows, results)
    if sweep.stop_signal:
        say(f"stopped by {signal.Signals(sweep.stop_signal).name}: sweep.csv has the finished flights")
        return 128 + sweep.stop_signal
    figures = [] if args.no_figures else write_figures(args, rows, results)
    write_report(args, rows, results, failures, wall, figures)
    write_readme(args, rows, wall, command)
    say(f"wrote {os.path.join(args.out, 'sweep.csv')} and report.md ({wall:.0f} s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
