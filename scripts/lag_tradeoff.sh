#!/usr/bin/env bash
# Path fit against pressure angle: the linkage synthesized with its timing
# lag range limited (synth linkage --max-lag-range), and for each the
# pressure-angle limit its cam needs to fit 0.5 m (--alpha-max auto) and
# the cam at the dissertation's 50 deg. H = 1.75 m; the limited searches
# use the default search (which also walks the unlimited designs down to
# the limit), the timing the linkage's own angles.
# Usage: bash scripts/lag_tradeoff.sh [build/synth] [LIMITS...]
set -u
synth=${1:-build/synth}
shift || true
limits=("$@")
[ ${#limits[@]} -gt 0 ] || limits=(0 95 90 85 80)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '| %-16s | %9s | %14s | %21s | %21s |\n' "max lag (deg)" "J (m)" "lag range (deg)" "alpha_max for 0.5 m" "cam pivot at 50 deg"
printf '|%s|%s|%s|%s|%s|\n' "------------------" "-----------" "----------------" "-----------------------" "-----------------------"
for m in "${limits[@]}"; do
  search=()
  [ "$m" = 0 ] || search=(--max-lag-range "$m")
  if ! "$synth" linkage -q "${search[@]}" -o "$dir/l.json" > "$dir/l.txt" 2>&1; then
    printf '| %-16s | %9s | %14s | %21s | %21s |\n' "$m" "none" "-" "-" "-"
    continue
  fi
  j=$(awk '/^  J = / { print $6 }' "$dir/l.txt")
  lag=$(awk '/timing lag range/ { print $4 }' "$dir/l.txt")
  "$synth" timing -q --linkage "$dir/l.json" --crank-angles design -o "$dir/t.json" > /dev/null 2>&1 ||
    { printf '| %-16s | %9s | %14s | %21s | %21s |\n' "$m" "$j" "$lag" "timing failed" "-"; continue; }
  auto=$("$synth" cam -q --timing "$dir/t.json" --no-cross-check 2>&1 | awk '/^cam \(/ { print $8 }')
  at50=$("$synth" cam -q --timing "$dir/t.json" --no-cross-check --alpha-max 50 --max-pivot-distance 100 2>&1 |
         awk '/pivot distance/ { print $3; exit } /infeasible/ { print "no cam"; exit }')
  printf '| %-16s | %9s | %14s | %21s | %21s |\n' "$m" "$j" "$lag" "${auto:-none}" "${at50:-none}"
done
