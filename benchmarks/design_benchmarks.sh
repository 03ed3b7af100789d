#!/usr/bin/env bash
# Wall time of each stage, of a whole design, and of the 39-height sweep
# (1.37-2.13 m, step 0.02) with 1 and 2 jobs, printed as a table with the
# targets of issue 6. Usage: bash benchmarks/design_benchmarks.sh [build/synth]
set -eu
synth=${1:-build/synth}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
seconds() {  # seconds COMMAND...: wall time of one run
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}
linkage=$(seconds "$synth" linkage -q -o "$dir/l.json")
timing=$(seconds "$synth" timing -q --linkage "$dir/l.json" -o "$dir/t.json")
cam=$(seconds "$synth" cam -q --timing "$dir/t.json" -o "$dir/c.json")
cam_fast=$(seconds "$synth" cam -q --no-cross-check --timing "$dir/t.json" -o "$dir/c2.json")
design=$(seconds "$synth" design -q -o "$dir/d")
sweep1=$(seconds "$synth" sweep heights -q --jobs 1 -o "$dir/s1.json")
sweep2=$(seconds "$synth" sweep heights -q --jobs 2 -o "$dir/s2.json")
printf '%-44s %10s %10s\n' "what" "seconds" "target"
printf '%-44s %10.2f %10s\n' "synth linkage (H = 1.75 m, defaults)" "$linkage" "< 2"
printf '%-44s %10.2f %10s\n' "synth timing" "$timing" ""
printf '%-44s %10.2f %10s\n' "synth cam (with the Ipopt cross-check)" "$cam" ""
printf '%-44s %10.2f %10s\n' "synth cam --no-cross-check" "$cam_fast" ""
printf '%-44s %10.2f %10s\n' "synth design (all stages, report, DXF)" "$design" "< 3"
printf '%-44s %10.2f %10s\n' "synth sweep heights, 39 designs, 1 job" "$sweep1" ""
printf '%-44s %10.2f %10s\n' "synth sweep heights, 39 designs, 2 jobs" "$sweep2" "< 60"
