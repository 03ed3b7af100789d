#!/usr/bin/env bash
# Path fit against the cam: the default (cam-aware) synth design at H = 1.75 m
# for each pressure-angle limit and cam size bound, every design judged by
# the exact stages. One row per (alpha_max, pivot-distance bound); the base
# radius bound scales with the pivot bound as the dissertation's built cam
# (0.086 / 0.291). A cell that no design reaches says why.
# Usage: bash scripts/cam_tradeoff.sh [build/synth] [ALPHAS] [PIVOT_BOUNDS]
#   e.g. bash scripts/cam_tradeoff.sh build/synth "35 40 45 50 55 60" "0.23 0.26 0.291 0.5"
set -u
synth=${1:-build/synth}
alphas=(${2:-35 40 45 50 55 60})
pivots=(${3:-0.291 0.5})
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '| %9s | %10s | %9s | %8s | %4s | %10s | %9s | %10s | %6s |\n' "alpha_max" "pivot <= m" "base <= m" "J (m)" "cam" "pivot (m)" "base (m)" "max alpha" "passed"
printf '|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n' "-----------" "------------" "-----------" "----------" "------" "------------" "-----------" "------------" "--------"
for a in "${alphas[@]}"; do
  for p in "${pivots[@]}"; do
    b=$(awk -v p="$p" 'BEGIN { printf "%.4f", p * 0.086 / 0.291 }')
    if "$synth" design -q --json --set cam.alpha_max_deg="$a" --set cam.max_pivot_distance_m="$p" \
         --set cam.max_base_radius_m="$b" -o "$dir/d" > "$dir/d.json" 2> "$dir/err"; then
      python3 - "$dir/d.json" "$a" "$p" "$b" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); c = d["cam"]["cam"]
print(f"| {sys.argv[2]:>9} | {sys.argv[3]:>10} | {sys.argv[4]:>9} | {d['linkage']['fit']['sum_distance_m']:8.4f} | "
      f"{c['direction']:>4} | {c['pivot_distance_m']:10.4f} | {c['base_radius_m']:9.4f} | {c['max_pressure_angle_deg']:10.2f} | "
      f"{str(d['passed']).lower():>6} |")
PY
    else
      printf '| %9s | %10s | %9s | %8s | %4s | %10s | %9s | %10s | %6s |\n' "$a" "$p" "$b" "none" "-" "-" "-" "-" "false"
      sed 's/^/    /' "$dir/err" | tail -1
    fi
  done
done
