#!/usr/bin/env bash
# Wall time of each stage, of a whole design (the default, which designs
# the linkage for its cam, and the stages one after the other), and with
# SWEEPS=1 of the 39-height sweep (1.37-2.13 m, step 0.02) with 1 and 2
# jobs, printed as a table with the targets and each figure's ratio to the
# linkage stage measured in the same run. Single commands: the median of 3
# runs (these machines are shared, single runs vary by up to 50 %).
# Usage: [SWEEPS=1] bash benchmarks/design_benchmarks.sh [build/synth]
set -eu
synth=${1:-build/synth}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/wall_time.sh"
linkage=$(median3 "$synth" linkage -q -o "$dir/l.json")
timing=$(median3 "$synth" timing -q --linkage "$dir/l.json" -o "$dir/t.json")
cam=$(median3 "$synth" cam -q --timing "$dir/t.json" -o "$dir/c.json")
cam_fast=$(median3 "$synth" cam -q --no-cross-check --timing "$dir/t.json" -o "$dir/c2.json")
cam_given=$(median3 "$synth" cam -q --no-cross-check --alpha-max 59.1 --timing "$dir/t.json" -o "$dir/c3.json")
sequential=$(dirname "$0")/../data/design-sequential.json
design=$(median3 "$synth" design -q -o "$dir/d")
design_seq=$(median3 "$synth" design -q --config "$sequential" -o "$dir/d2")
if [ "${SWEEPS:-0}" = 1 ]; then
  sweep1=$(seconds "$synth" sweep heights -q --jobs 1 -o "$dir/s1.json")
  sweep2=$(seconds "$synth" sweep heights -q --jobs 2 -o "$dir/s2.json")
fi
row() { printf '%-52s %9.2f %8.2f %8s\n' "$1" "$2" "$(awk -v a="$2" -v b="$linkage" 'BEGIN { print a / b }')" "$3"; }
printf '%-52s %9s %8s %8s\n' "what" "seconds" "x linkage" "target"
row "synth linkage (H = 1.75 m, defaults; the baseline)" "$linkage" "< 2"
row "synth timing" "$timing" ""
row "synth cam (alpha_max auto, Ipopt cross-check)" "$cam" ""
row "synth cam --no-cross-check (alpha_max auto)" "$cam_fast" ""
row "synth cam --no-cross-check --alpha-max 59.1" "$cam_given" ""
row "synth design (cam-aware linkage, all stages, report, DXF)" "$design" "<= 5x"
row "synth design --config data/design-sequential.json" "$design_seq" "< 3"
if [ "${SWEEPS:-0}" = 1 ]; then
  row "synth sweep heights, 39 designs, 1 job" "$sweep1" ""
  row "synth sweep heights, 39 designs, 2 jobs" "$sweep2" ""
fi
