#!/usr/bin/env bash
# deploy/run-tests.sh — the README's test command: bootstrap (install, build), install the
# independent MCAP reader used by the tests, then every unit and integration test through ctest.
#
#   deploy/run-tests.sh [ctest arguments...]     e.g. deploy/run-tests.sh -L unit
#   deploy/run-tests.sh --sanitize address [ctest arguments...]
#       ASan + UBSan build in build-asan/: every unit test but the slow ones, and the DDS-contract
#       and vehicle-side integration tests with the executables they start (CTest label asan); a
#       report of any process, test or started executable, fails the run.
#   deploy/run-tests.sh --sanitize thread [ctest arguments...]
#       TSan build in build-tsan/: the unit tests of the DDS layer, the service library and the
#       services (label tsan); Fast DDS' own races are suppressed (deploy/sanitizers/tsan.supp).
#   deploy/run-tests.sh --style
#       the C++ lines changed since .ci/style-base comply with .clang-format and .clang-tidy
#       (deploy/check-style.py; --fix there rewrites them).
#
# CI (.ci/run) runs all four. docs/testing.md says what each covers and how long it takes.
# Environment: CURVETRACK_BUILD_DIR (the build folder), CURVETRACK_TEST_JOBS (ctest -j, default 2).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=tests
sanitize=
case "${1:-}" in
  --sanitize)
    case "${2:-}" in
      address|thread) sanitize=$2 ;;
      *) echo "run-tests.sh: --sanitize takes address or thread" >&2; exit 2 ;;
    esac
    shift 2 ;;
  --style) mode=style; shift ;;
  -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
esac

if [ "$mode" = style ]; then
  build_dir=${CURVETRACK_BUILD_DIR:-$root/build}
  "$root/deploy/bootstrap.sh" --build-dir "$build_dir" --style-tools
  exec python3 "$root/deploy/check-style.py" --build-dir "$build_dir" "$@"
fi

labels=()
case "$sanitize" in
  "") build_dir=${CURVETRACK_BUILD_DIR:-$root/build}
      "$root/deploy/bootstrap.sh" --build-dir "$build_dir" ;;
  address) build_dir=${CURVETRACK_BUILD_DIR:-$root/build-asan}; labels=(-L '^asan$')
      "$root/deploy/bootstrap.sh" --build-dir "$build_dir" --sanitize address --target tests-asan ;;
  thread) build_dir=${CURVETRACK_BUILD_DIR:-$root/build-tsan}; labels=(-L '^tsan$')
      "$root/deploy/bootstrap.sh" --build-dir "$build_dir" --sanitize thread --target tests-tsan ;;
esac

# @mcap/core and Foxglove's message libraries, pinned in tests/tools/package.json: the recorder's
# files must open and decode in them. Installed again when one is missing (npm ls fails then).
if [ -f "$root/tests/tools/package.json" ] && ! (cd "$root/tests/tools" && npm ls --depth=0 >/dev/null 2>&1); then
  echo "[run-tests] npm install (tests/tools)"
  (cd "$root/tests/tools" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
fi

# Stale shared-memory segments of killed Fast DDS processes would only waste space; clear them.
fastdds shm clean >/dev/null 2>&1 || true

cd "$build_dir"
if [ -z "$sanitize" ]; then
  exec ctest --output-on-failure -j"${CURVETRACK_TEST_JOBS:-2}" --timeout 300 "$@"
fi

# Every process started by a test (tests, services, tools) inherits these options and writes its
# reports to $reports/<sanitizer>.<pid>: a report fails the run even where a test would not notice
# (a child killed on purpose, an exit code not checked).
reports=$build_dir/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
supp=$root/deploy/sanitizers
# new_delete_type_mismatch=0: Fast DDS 2.9.1's RTPSReader/RTPSWriter destructors delete the statistics
# part with another size than it was allocated with, in every process that deletes a participant;
# ASan can only turn that check off, not suppress it per library (docs/testing.md).
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:new_delete_type_mismatch=0"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:second_deadlock_stack=1:print_suppressions=0"
code=0
ctest --output-on-failure -j"${CURVETRACK_TEST_JOBS:-2}" --timeout 300 "${labels[@]}" "$@" || code=$?
shopt -s nullglob
found=("$reports"/*)
if [ ${#found[@]} -gt 0 ]; then
  echo "[run-tests] $sanitize sanitizer: ${#found[@]} report(s) in $reports:" >&2
  for f in "${found[@]}"; do echo "==== $f" >&2; head -c 20000 "$f" >&2; done
  [ "$code" = 0 ] && code=1
else
  echo "[run-tests] $sanitize sanitizer: no reports"
fi
exit "$code"
