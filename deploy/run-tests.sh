#!/usr/bin/env bash
# deploy/run-tests.sh — the README's test command: bootstrap (install, build), install the
# independent MCAP reader used by the tests, then every unit and integration test through ctest.
#
#   deploy/run-tests.sh [ctest arguments...]     e.g. deploy/run-tests.sh -L unit
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${CURVETRACK_BUILD_DIR:-$root/build}
"$root/deploy/bootstrap.sh" --build-dir "$build_dir"

# @mcap/core, pinned in tests/tools/package.json: the recorder's files must open in it.
if [ -f "$root/tests/tools/package.json" ] && [ ! -d "$root/tests/tools/node_modules/@mcap/core" ]; then
  echo "[run-tests] npm install (tests/tools)"
  (cd "$root/tests/tools" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

# Stale shared-memory segments of killed Fast DDS processes would only waste space; clear them.
fastdds shm clean >/dev/null 2>&1 || true

cd "$build_dir"
exec ctest --output-on-failure -j"${CURVETRACK_TEST_JOBS:-2}" --timeout 300 "$@"
