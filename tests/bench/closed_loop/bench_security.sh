#!/bin/sh
# The cost of DDS Security on the lockstep loop: bench_closed_loop.sh plain, then with every
# service secure (a keystore of deploy/security/make-keystore.sh made for the run: PKI-DH
# authentication, access control, AES-GCM encryption of every topic, signed RTPS messages),
# ROUNDS times alternately, and the steps/s of each run side by side.
#   tests/bench/closed_loop/bench_security.sh [BIN_DIR] [STEPS] [ROUNDS]
# BIN_DIR defaults to build/bin, STEPS to 20000, ROUNDS to 2. Not run by ctest: a measurement.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../../.." && pwd)
bin=${1:-$repo/build/bin}
steps=${2:-20000}
rounds=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$repo/deploy/security/make-keystore.sh" "$work/keystore" >/dev/null
rate() { awk '/steps_per_second/ { print $2 }' "$1"; }
plain_rates=""
secure_rates=""
i=0
while [ "$i" -lt "$rounds" ]; do
  "$here/bench_closed_loop.sh" "$bin" "$steps" >"$work/plain.txt"
  SECURITY="$work/keystore" "$here/bench_closed_loop.sh" "$bin" "$steps" >"$work/secure.txt"
  p=$(rate "$work/plain.txt")
  s=$(rate "$work/secure.txt")
  echo "round $((i + 1)): plain $p steps/s, secure $s steps/s"
  grep -h 'timeouts\|wakeups' "$work/plain.txt" | sed 's/^/  plain:  /'
  grep -h 'timeouts\|wakeups' "$work/secure.txt" | sed 's/^/  secure: /'
  plain_rates="$plain_rates $p"
  secure_rates="$secure_rates $s"
  i=$((i + 1))
done
echo "steps: $steps  plain:$plain_rates  secure:$secure_rates" |
  awk '{ print }'
echo "$plain_rates|$secure_rates" | awk -F'|' '{
  np = split($1, p, " "); ns = split($2, s, " "); sp = 0; ss = 0
  for (i = 1; i <= np; ++i) sp += p[i]; for (i = 1; i <= ns; ++i) ss += s[i]
  printf "mean: plain %.0f steps/s, secure %.0f steps/s, secure/plain %.2f\n", sp / np, ss / ns, (ss / ns) / (sp / np) }'
