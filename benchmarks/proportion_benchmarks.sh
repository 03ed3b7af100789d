#!/usr/bin/env bash
# The sweep benchmark over leg proportions at one height: thigh / H
# 0.225-0.265 by 0.01, shank / H 0.236-0.256 by 0.01 (15 legs), every leg
# searched on its own against the default (the middle leg searched, every
# other carried from it across proportions and re-checked).
# Usage: [JOBS=2] bash benchmarks/proportion_benchmarks.sh [build/synth]
exec bash "$(dirname "$0")/sweep_benchmarks.sh" "${1:-build/synth}" --from 1.75 --to 1.75 --step 0.01 \
  --thigh-ratio 0.225:0.265:0.01 --shank-ratio 0.236:0.256:0.01
