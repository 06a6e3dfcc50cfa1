#!/usr/bin/env bash
# deploy/bootstrap.sh — make this checkout ready to run: install the Debian packages it needs
# (only those missing), configure once, build (incrementally). Idempotent, and fast when nothing
# changed. Both README commands go through it.
#
#   deploy/bootstrap.sh [--build-dir DIR] [--no-tests] [--quiet] [--sanitize address|thread] [--target T]
#                       [--style-tools]
#
# --sanitize: a sanitizer build instead of Release (ASan + UBSan, or TSan; -O1, no benchmarks), for
# deploy/run-tests.sh --sanitize; --target: build only that target (e.g. tests-asan);
# --style-tools: also install clang-format and clang-tidy (deploy/run-tests.sh --style).
# Environment: CURVETRACK_BUILD_DIR (default: build/ in the checkout), CURVETRACK_JOBS (default: nproc).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${CURVETRACK_BUILD_DIR:-$root/build}
with_tests=ON
quiet=0
sanitize=
target=
style_tools=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --no-tests) with_tests=OFF; shift ;;
    --quiet) quiet=1; shift ;;
    --sanitize)
      case "${2:-}" in address|thread) sanitize=$2 ;; *) echo "bootstrap.sh: --sanitize takes address or thread" >&2; exit 2 ;; esac
      shift 2 ;;
    --target) target=${2:?}; shift 2 ;;
    --style-tools) style_tools=1; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bootstrap.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

log() { [ "$quiet" = 1 ] || echo "[bootstrap] $*"; }

# Debian 12 packages: build tools, Fast DDS 2.9.1 and its code generator, the libraries, the test
# frameworks, and what the launcher, the report, the sweep's figures and the MCAP reader check use;
# OpenSSL for DDS Security (the keystore checks, deploy/security/make-keystore.sh);
# Cyclone DDS for the other-vendor interop test.
packages=(
  build-essential cmake pkg-config
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libssl-dev openssl
  libeigen3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-yaml python3-matplotlib
  iproute2 nftables procps
  cyclonedds-dev cyclonedds-tools
)
[ "$style_tools" = 1 ] && packages+=(clang-format clang-tidy git)
# Node.js runs the independent MCAP reader (@mcap/core) in the tests; keep a newer one if present.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" = 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=${CURVETRACK_JOBS:-$(nproc)}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  if [ -n "$sanitize" ]; then
    # -O1: the sanitizers' usual trade of build time against run time; -g1: file:line in reports.
    log "configuring $build_dir (sanitize=$sanitize, -O1)"
    cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
      -DCURVETRACK_SANITIZE="$sanitize" -DCURVETRACK_BUILD_BENCHMARKS=OFF -DCURVETRACK_BUILD_TESTS=$with_tests >/dev/null
  else
    log "configuring $build_dir (Release)"
    cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DCURVETRACK_BUILD_TESTS=$with_tests >/dev/null
  fi
fi
log "building ${target:-everything} (-j$jobs; full log in $build_dir/build.log)"
if ! cmake --build "$build_dir" -j"$jobs" ${target:+--target "$target"} >"$build_dir/build.log" 2>&1; then
  grep -E "error|Error" "$build_dir/build.log" | head -40 >&2
  echo "[bootstrap] build failed: see $build_dir/build.log" >&2
  exit 1
fi
log "ready: executables in $build_dir/bin"
