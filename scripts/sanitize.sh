#!/usr/bin/env bash
# The test suite built once with AddressSanitizer + UndefinedBehaviorSanitizer
# (g++, -O1); the unit tests, the short run of every command and the
# hostile-input cases (the labels unit, smoke and hardening) run under it,
# and any report fails them. The long CLI
# tests run once, in the Release build (docs/testing.md). Called by
# `bootstrap.sh test`.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DSYNTH_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-asan -j"$jobs"
# Leak checking is off: the third-party solvers' one-time allocations (glog,
# MUMPS) would be reported, and they are not ours to fix.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$jobs" --no-tests=error -L 'unit|smoke|hardening'
