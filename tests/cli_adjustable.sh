#!/usr/bin/env bash
# synth adjustable and synth family on a cheap configuration: one machine
# serving neighbouring heights (every check passed at each, the linkage
# shared but for the hip setting, one cam), and a family whose sizes cover
# the range with no gap or overlap.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
cat > "$dir/cheap.json" <<'JSON'
{"linkage": {"starts": 20, "cam_aware": false}, "timing": {"degree": 24},
 "cam": {"alpha_max_deg": 60, "max_pivot_distance_m": 0.6, "max_base_radius_m": null, "samples": 1800}}
JSON
check() {  # check NAME PYTHON-ASSERTIONS FILE
  if python3 - "$3" <<PY
import json, sys
d = json.load(open(sys.argv[1]))
$2
PY
  then pass=$((pass+1)); else echo "FAIL ($1)"; fail=$((fail+1)); fi
}

run() {  # run COMMAND ARGS...: exit 0 expected
  if "$synth" "$@" -q --config "$dir/cheap.json" > "$dir/stdout"; then pass=$((pass+1)); else echo "FAIL ($*): exit $?"; fail=$((fail+1)); fi
}

run adjustable --from 1.74 --to 1.76 -o "$dir/adj.json"
check "every height served by one machine" '
hs = d["heights"]
assert [h["height_m"] for h in hs] == [1.74, 1.75, 1.76], hs
assert d["passed"] and all(h["passed"] for h in hs)
shared = ["coupler_m", "rocker_m", "frame_m", "frame_angle_deg", "crank_m", "coupler_point_m", "coupler_point_angle_deg"]
for h in hs:
    for k in shared:
        assert abs(h["linkage"][k] - hs[0]["linkage"][k]) < 1e-9, (k, h["height_m"])
    names = {c["stage"] + "." + c["check"]: c for c in h["checks"]}
    assert names["cam.profile_difference_deg"]["value"] <= 1e-9
    assert names["simulation.outside_band"]["pass"]
    assert h["hip_band_margin_deg"] >= 0 and h["knee_band_margin_deg"] >= 0
pivots = [tuple(h["linkage"]["crank_pivot_m"]) for h in hs]
assert len(set(pivots)) == 3, pivots  # the hip setting differs per height
# The fit is best near the middle, where the sum over heights pulls the machine.
assert hs[1]["J_m"] < hs[0]["J_m"] and hs[1]["J_m"] < hs[2]["J_m"]
' "$dir/adj.json"

run family --from 1.74 --to 1.77 -o "$dir/family.json"
check "the sizes cover the range with no gap or overlap" '
sizes = d["sizes"]
assert d["size_count"] == len(sizes) >= 1
assert abs(sizes[0]["from_m"] - 1.74) < 1e-9 and abs(sizes[-1]["to_m"] - 1.77) < 1e-9
for a, b in zip(sizes, sizes[1:]):
    assert abs(b["from_m"] - a["to_m"] - 0.01) < 1e-9, (a["to_m"], b["from_m"])
table = [h["height_m"] for s in sizes for h in s["heights"]]
assert table == [1.74, 1.75, 1.76, 1.77], table
assert all(h["passed"] for s in sizes for h in s["heights"])
' "$dir/family.json"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
