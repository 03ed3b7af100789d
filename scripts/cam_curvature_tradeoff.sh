#!/usr/bin/env bash
# What a blunter cam costs the default design (H = 1.75 m, `synth design`,
# alpha_max 50 deg, the linkage designed for its cam): for each least pitch
# radius ratio k (cam.min_pitch_radius_ratio, the convex pitch curve's least
# radius of curvature over the roller radius; the profile's is k - 1 of it),
# the path J, the cam's pivot distance and base radius, the profile's least
# convex radius (held at the cam's own extremes, between the samples too),
# the largest Hertz stress at the roller and the constraints that hold the
# cam. About 20 s a row.
# Usage: bash scripts/cam_curvature_tradeoff.sh [build/synth]
set -eu
synth=${1:-build/synth}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
echo "| k | J (m) | pivot distance (m) | base radius (m) | least convex profile radius (mm) | largest contact stress (MPa) | held by |"
echo "|---|---|---|---|---|---|---|"
for k in 1.1 1.5 2 2.5 3; do
  if "$synth" design -q --json -o "$dir/design" --set cam.min_pitch_radius_ratio=$k > "$dir/d.json" 2> "$dir/err"; then
    python3 - "$dir/d.json" "$k" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cam = d["cam"]["cam"]
held = ", ".join("%s at %.1f deg" % (a["kind"], a["cam_deg"]) for a in cam["active"])
print("| %s | %.4f | %.4f | %.4f | %.1f | %.0f | %s |" % (
    sys.argv[2], d["linkage"]["fit"]["sum_distance_m"], cam["pivot_distance_m"], cam["base_radius_m"],
    1000 * cam["min_convex_profile_curvature_radius_m"], d["dynamics"]["contact"]["max_stress_pa"] / 1e6, held))
PY
  else
    echo "| $k | none: $(tail -n 1 "$dir/err") | | | | | |"
  fi
done
