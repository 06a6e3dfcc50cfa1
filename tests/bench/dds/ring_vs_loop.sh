#!/bin/sh
# The raw three-process ring (reliable and best effort) and the lockstep loop sim + estimator +
# controller on the 6-DOF model, one after the other in one run, side by side (docs/performance.md).
#   tests/bench/dds/ring_vs_loop.sh [BUILD_DIR] [ROUNDS]
# BUILD_DIR defaults to build, ROUNDS (ring rounds and loop steps) to 20000. Not run by ctest.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
build=${1:-$repo/build}
rounds=${2:-20000}
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-$(( ($$ % 100) + 100 ))}
reliable=$("$build/bench/bench_dds_ring" --rounds "$rounds" --qos reliable)
best_effort=$("$build/bench/bench_dds_ring" --rounds "$rounds" --qos best_effort)
loop=$("$repo/tests/bench/closed_loop/bench_closed_loop.sh" "$build/bin" "$rounds" fixed_wing 1)
rate() { echo "$1" | sed -n 's/.*rounds_per_second: \([0-9.]*\).*/\1/p'; }
steps=$(echo "$loop" | sed -n 's/^steps_per_second: \([0-9.]*\).*/\1/p')
timeouts=$(echo "$loop" | sed -n 's/^ *lockstep_timeouts: \([0-9]*\).*/\1/p' | head -1)
r=$(rate "$reliable")
b=$(rate "$best_effort")
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-52s %10s %8s\n' "set-up (3 hops per round or step)" "per second" "x ring"
printf '%-52s %10s %8s\n' "ring, reliable (VehicleState, state QoS)" "$r" "1.00"
printf '%-52s %10s %8s\n' "ring, best effort (sensor QoS)" "$b" "$(awk -v a="$b" -v r="$r" 'BEGIN { printf "%.2f", a / r }')"
printf '%-52s %10s %8s\n' "lockstep loop sim + estimator + controller (6-DOF)" "$steps" "$(awk -v a="$steps" -v r="$r" 'BEGIN { printf "%.2f", a / r }')"
echo "lockstep timeouts: ${timeouts:-?}; best-effort ring: $(echo "$best_effort" | sed -n 's/.*resent: \([0-9]*\).*/\1/p') samples sent again"
