#!/usr/bin/env bash
# What safety costs the default design (H = 1.75 m, `synth design`): for a
# nominal reach margin, and for designs made to keep the knee off full
# extension for every machine within a tolerance (tolerance.enforce), the
# path J, the reach margin at every instant, the worst machine within the
# tolerance (+-0.5 mm unless the row says; linearized) and the least of
# 1000 Monte Carlo machines, how many of them overreach, and the safe hip
# window (the largest centred square). A row with "none" found no design
# meeting every enforced check. Several minutes, most of them the +-0.5 mm rows.
# Usage: bash scripts/safety_tradeoff.sh [build/synth]
set -eu
synth=${1:-build/synth}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
row() {
  local label=$1
  shift
  if "$synth" design -q --json -o "$dir/design" "$@" > "$dir/d.json" 2> "$dir/err"; then
    python3 - "$dir/d.json" "$label" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
s, t = d["safety"], d["safety"]["tolerance"]
print("| %s | %.4f | %.3f | %.2f | %.2f | %.2f | %d | %.3f |" % (
    sys.argv[2], d["linkage"]["fit"]["sum_distance_m"], 1000 * s["motion"]["reach_margin_m"], 1000 * t["length_m"],
    1000 * t["linearized_worst"]["reach_margin_m"], 1000 * t["monte_carlo"]["min_reach_margin_m"],
    t["monte_carlo"]["overreaching"], 1000 * s["hip_window"]["box_half_width_m"]))
PY
  else
    echo "| $label | none | | | | | | |"
  fi
}
echo "| design | J (m) | reach margin (mm) | tolerance +- (mm) | worst machine, linearized (mm) | least of 1000 machines (mm) | machines overreaching | hip window +- (mm) |"
echo "|---|---|---|---|---|---|---|---|"
for m in 0 0.0002 0.0005 0.001 0.0015; do row "reach margin $m m" --set linkage.reach_margin_m=$m; done
for t in 0.00025 0.0004 0.0005; do
  row "robust to +-$t m" --set tolerance.enforce=true --set tolerance.length_m=$t
done
row "robust to +-0.0005 m, bands +-1.5 SD" --set tolerance.enforce=true --set linkage.band_sd=1.5
