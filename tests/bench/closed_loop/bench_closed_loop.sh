#!/bin/sh
# Lockstep closed-loop rate of sim + estimator + controller (+ planner) over Fast DDS, in steps/s.
#   tests/bench/closed_loop/bench_closed_loop.sh [BIN_DIR] [STEPS] [MODEL] [WITH_ESTIMATOR]
# BIN_DIR defaults to build/bin, STEPS to 20000, MODEL to fixed_wing (or kinematic), WITH_ESTIMATOR
# to 1 (0: the sim publishes the state itself, the training set-up). Prints the sim's run summary
# (steps, wall_time, steps_per_second, lockstep timeouts) and the thread wake-ups per step of the
# controller and estimator. Not run by ctest: a measurement (KEEP_LOGS=DIR keeps the logs).
# RECORD=1 also records /uav1 (everything but the IRL samples) with curvetrack-recorder, started
# first; SIM_ARGS adds sim arguments (e.g. "-p wait_for_recorder:=recorder"). The recorder's
# per-topic counts are printed after the summary. SECURITY=KEYSTORE runs every service with DDS
# Security (--security KEYSTORE, deploy/security/make-keystore.sh); bench_security.sh compares.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
bin=${1:-$repo/build/bin}
steps=${2:-20000}
model=${3:-fixed_wing}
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
secure=""
[ -n "${SECURITY:-}" ] && secure="--security $SECURITY"
recorder_pid=""
if [ "${RECORD:-0}" = 1 ]; then
  # shellcheck disable=SC2086
  "$bin/curvetrack-recorder" $secure -o "$out/run.mcap" --namespaces /uav1 --deny /uav1/learning/samples >"$out/recorder.log" 2>&1 &
  recorder_pid=$!
  sleep 1
fi
# shellcheck disable=SC2086
"$bin/curvetrack-planner" $secure --ns /uav1 -p path_file:="$repo/deploy/paths/training.yaml" >"$out/planner.log" 2>&1 &
pids="$pids $!"
# shellcheck disable=SC2086
"$bin/curvetrack-controller" $secure --ns /uav1 -p use_sim_time:=true -p kind:=irl \
    -p policy_file:="$repo/deploy/policies/default.yaml" >"$out/controller.log" 2>&1 &
pids="$pids $!"
if [ "$with_estimator" = 1 ]; then
  # shellcheck disable=SC2086
  "$bin/curvetrack-estimator" $secure --ns /uav1 -p use_sim_time:=true -p publish_mode:=clock >"$out/estimator.log" 2>&1 &
  pids="$pids $!"
  state="-p publish_state:=false"
else
  state="-p publish_state:=true -p publish_sensors:=false"
fi
# shellcheck disable=SC2086
# The training path's box (14 <= u_v <= 24) needs an airframe that holds 14 m/s: the 7 kg variant
# (the published 13.5 kg one sinks at the box minimum and reaches the ground after ~200 s).
"$bin/curvetrack-sim" $secure --ns /uav1 -p mode:=lockstep -p model:="$model" $state -p max_steps:="$steps" \
    -p fixed_wing.mass:=7 -p fixed_wing.airspeed_min:=11 \
    -p summary_file:="$out/summary.yaml" ${SIM_ARGS:-} >"$out/sim.log" 2>&1
echo "model: $model  estimator: $with_estimator  steps: $steps  security: ${SECURITY:+on}${SECURITY:-off}  (ROS_DOMAIN_ID $ROS_DOMAIN_ID)"
cat "$out/summary.yaml"
# Thread wake-ups (voluntary context switches of all threads, start-up included) per step: what a
# lockstep step costs besides computation.
wakeups() {
  total=0
  for status in /proc/"$1"/task/*/status; do
    n=$(awk '/^voluntary_ctxt_switches/ {print $2}' "$status" 2>/dev/null || echo 0)
    total=$((total + ${n:-0}))
  done
  awk -v t="$total" -v s="$steps" 'BEGIN { printf "%.2f", t / s }'
}
set -- $pids
printf 'wakeups_per_step: {controller: %s' "$(wakeups "$2")"
[ "$with_estimator" = 1 ] && printf ', estimator: %s' "$(wakeups "$3")"
printf '}\n'
if [ -n "$recorder_pid" ]; then
  kill -INT "$recorder_pid" && wait "$recorder_pid" || true
  sed -n '/topic counts/,$p' "$out/recorder.log"
fi
