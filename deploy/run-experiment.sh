#!/usr/bin/env bash
# deploy/run-experiment.sh — the README's main command: bootstrap (install what is missing, build
# incrementally), then the paper experiment (deploy/experiments/paper/run.py): phase 1 learns a policy
# by IRL on the kinematic sim, phase 2 flies it and the four baselines on the 6-DOF sim over the HIL
# path, phase 3 learns from flight on the 6-DOF sim, phase 4 sweeps winds and seeds, then
# curvetrack-report writes the metrics table and figures.
#
#   deploy/run-experiment.sh [--out DIR] [--quick] [--publish] [--wind E,N] [--seed N] [--no-flight-learning]
#                            [--hosts netns] [--fleet N]
#
#   --out DIR     output folder (default: build/experiments/paper-<UTC timestamp>)
#   --quick       a short smoke version (few iterations, 40 s flights), under a minute
#   --publish     also copy the report to docs/results/paper/ (the committed copy)
#   --wind E,N    phase 2's steady wind [m/s] (default 3,0); --seed N its gust seed (default 7)
#   --no-flight-learning  skip phases 3 and 4
#   --hosts netns every flight split: the onboard loop on a vehicle host, the rest on a ground host,
#                 network namespaces joined by a veth link (root; docs/deployment.md)
#   --fleet N     phase 1's vehicles in the one lockstep sim (default 10; 1: one vehicle, the same policy)
# Environment: CURVETRACK_BUILD_DIR (default build/), ROS_DOMAIN_ID (DDS domain, default 0).
# Ctrl-C stops every service cleanly.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${CURVETRACK_BUILD_DIR:-$root/build}
# Check the arguments before the (possibly long) bootstrap; run.py checks them again.
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[i]}" in
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    --quick|--publish|--no-flight-learning) ;;
    --out|--policy|--bin-dir|--wind|--seed|--hosts|--fleet)
      if [ $((i + 1)) -ge ${#args[@]} ]; then echo "run-experiment.sh: ${args[i]} needs a value" >&2; exit 2; fi
      i=$((i + 1)) ;;
    --out=*|--policy=*|--bin-dir=*|--wind=*|--seed=*|--hosts=*|--fleet=*) ;;
    *) echo "run-experiment.sh: unknown option '${args[i]}' (see --help)" >&2; exit 2 ;;
  esac
done
"$root/deploy/bootstrap.sh" --build-dir "$build_dir"
# Stale shared-memory segments of killed Fast DDS processes would only waste space; clear them.
fastdds shm clean >/dev/null 2>&1 || true
command_line="deploy/run-experiment.sh${*:+ $*}"
exec python3 "$root/deploy/experiments/paper/run.py" --bin-dir "$build_dir/bin" --command "$command_line" "$@"
