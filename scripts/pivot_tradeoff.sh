#!/usr/bin/env bash
# Where the machine may stand against how well it fits: J (sum of
# distances, m) / rms distance (mm) of the best design (by Eq. 2.16, the
# mean squared distance) of `synth linkage --backend ipopt` at H = 1.75 m for
# pivot regions from free to the floor, under several size bounds. Each row
# is one design meeting every condition, or "none" when no design was found.
# Usage: bash scripts/pivot_tradeoff.sh [build/synth]
set -eu
synth=${1:-build/synth}
height=1.75
regions=("any" "floor:-0.4" "floor:-0.2" "floor:0" "floor")
labels=("anywhere" "up to 0.4 m above the lowest ankle point" "up to 0.2 m above it" "below the lowest ankle point"
        "floor: 0.05 m below it (the default floor)")
sizes=(2.1 2.45 2.8 3.5)  # 1.2 H (the default), 1.4 H, 1.6 H, 2 H
printf '| %-48s |' "pivot region \\ max size (m)"
for s in "${sizes[@]}"; do printf ' %14s |' "$s"; done
printf '\n|%s|' "$(printf -- '-%.0s' $(seq 50))"
for s in "${sizes[@]}"; do printf '%s|' "----------------"; done
printf '\n'
for k in "${!regions[@]}"; do
  printf '| %-48s |' "${labels[$k]}"
  for s in "${sizes[@]}"; do
    j=$("$synth" linkage --height "$height" --pivot-region "${regions[$k]}" --max-size "$s" --backend ipopt -q 2>/dev/null |
        awk '/^  J = / { sub(",", "", $9); printf "%s / %.1f", $6, 1000 * $9 }') || true
    printf ' %14s |' "${j:-none}"
  done
  printf '\n'
done
