#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   bash scripts/bootstrap.sh design   install what is missing, build, design the trainer for H = 1.75 m (synth design)
#   bash scripts/bootstrap.sh test     install what is missing, build, run every test in Release,
#                                      then the unit tests and the CLI smoke under ASan + UBSan,
#                                      then the fuzzers (docs/testing.md)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-design}
packages=(g++ cmake make pkg-config
          libceres-dev coinor-libipopt-dev libeigen3-dev libcgal-dev libboost-dev
          nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev libdxflib-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm bundles the report's charting library at build time; the tests open
# the report in Debian's Chromium. Either may come from elsewhere already.
command -v npm > /dev/null || missing+=(nodejs npm)
# The tests also run sweeps on GNU parallel (Debian's parallel) and read JSON with python3.
if [ "$mode" = test ]; then
  command -v chromium > /dev/null || missing+=(chromium)
  command -v python3 > /dev/null || missing+=(python3)  # the CLI tests check their JSON with it
  case "$(parallel --version 2>&1 || true)" in *"GNU parallel"*) ;; *) missing+=(parallel) ;; esac  # not moreutils' parallel
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
part_start=$SECONDS
part() {  # part NAME: how long the part just ended took, on stderr
  echo "bootstrap: $1 took $((SECONDS - part_start)) s" >&2
  part_start=$SECONDS
}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
part "install and Release build"

case "$mode" in
  design)
    ./build/synth design --height 1.75 -o build/design-H1.75
    ;;
  test)
    # Every test once in Release; then the unit tests and the CLI smoke
    # under AddressSanitizer + UndefinedBehaviorSanitizer; then every file
    # parser's libFuzzer target for a bounded time.
    ctest --test-dir build --output-on-failure --no-tests=error -j"$jobs"
    part "Release tests"
    bash scripts/sanitize.sh
    part "sanitized build and tests"
    FUZZ_SECONDS=${FUZZ_SECONDS:-10} bash scripts/fuzz.sh
    part "fuzzers"
    ;;
  *)
    echo "usage: bash scripts/bootstrap.sh design|test" >&2
    exit 2
    ;;
esac
