#!/bin/sh
# Lockstep closed-loop rate of sim + estimator + controller (+ planner) over Fast DDS, in steps/s.
#   tests/bench/closed_loop/bench_closed_loop.sh [BIN_DIR] [STEPS] [MODEL] [WITH_ESTIMATOR]
# BIN_DIR defaults to build/bin, STEPS to 20000, MODEL to kinematic (or fixed_wing), WITH_ESTIMATOR
# to 1 (0: the sim publishes the state itself, the training set-up). Prints the sim's run summary
# (steps, wall_time, steps_per_second, lockstep timeouts). Not run by ctest: a measurement.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
bin=${1:-$repo/build/bin}
steps=${2:-20000}
model=${3:-kinematic}
with_estimator=${4:-1}
out=$(mktemp -d)
pids=""
# KEEP_LOGS=DIR keeps the services' logs (the estimator prints its counters when it stops).
cleanup() {
  [ -n "$pids" ] && kill $pids 2>/dev/null && wait $pids 2>/dev/null
  [ -n "${KEEP_LOGS:-}" ] && cp -r "$out" "$KEEP_LOGS"
  rm -rf "$out"
}
trap cleanup EXIT
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-$(( ($$ % 100) + 100 ))}
"$bin/curvetrack-planner" --ns /uav1 -p path_file:="$repo/deploy/paths/training.yaml" >"$out/planner.log" 2>&1 &
pids="$pids $!"
"$bin/curvetrack-controller" --ns /uav1 -p use_sim_time:=true -p kind:=irl \
    -p policy_file:="$repo/deploy/policies/default.yaml" >"$out/controller.log" 2>&1 &
pids="$pids $!"
if [ "$with_estimator" = 1 ]; then
  "$bin/curvetrack-estimator" --ns /uav1 -p use_sim_time:=true -p publish_mode:=clock >"$out/estimator.log" 2>&1 &
  pids="$pids $!"
  state="-p publish_state:=false"
else
  state="-p publish_state:=true -p publish_sensors:=false"
fi
# shellcheck disable=SC2086
"$bin/curvetrack-sim" --ns /uav1 -p mode:=lockstep -p model:="$model" $state -p max_steps:="$steps" \
    -p summary_file:="$out/summary.yaml" >"$out/sim.log" 2>&1
echo "model: $model  estimator: $with_estimator  steps: $steps  (ROS_DOMAIN_ID $ROS_DOMAIN_ID)"
cat "$out/summary.yaml"
