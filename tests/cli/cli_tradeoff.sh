#!/usr/bin/env bash
# synth tradeoff: a 2 x 2 grid (pressure-angle limits x cam size bounds) run
# whole with 2 jobs and as two shards merged gives the same table; the
# front is monotone (J non-increasing as either bound loosens), every cell's
# design meets the cell's bounds and passed every check of synth design,
# and a carried design is the designing cell's own; the design of a cell is
# the one synth design makes with those bounds.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fast=(--set linkage.starts=30 --set linkage.refine=2)
grid=(--alpha 45,50 --size-bounds 0.26/0.075,0.5 "${fast[@]}" -q)
"$synth" tradeoff "${grid[@]}" --shard 1/2 -o "$dir/s1.json" > /dev/null &
one=$!
"$synth" tradeoff "${grid[@]}" --shard 2/2 -o "$dir/s2.json" > /dev/null || { echo "FAIL: shard 2/2"; exit 1; }
wait $one || { echo "FAIL: shard 1/2"; exit 1; }
"$synth" tradeoff merge "$dir/s2.json" "$dir/s1.json" -o "$dir/merged.json" --csv "$dir/merged.csv" --report "$dir/merged.html" \
  > "$dir/merged.txt" || { echo "FAIL: merge"; exit 1; }
"$synth" tradeoff "${grid[@]}" --jobs 2 -o "$dir/whole.json" > /dev/null || { echo "FAIL: whole grid"; exit 1; }
# One cell again with synth design: the same design.
"$synth" design -q "${fast[@]}" --set cam.alpha_max_deg=50 --set cam.max_pivot_distance_m=0.26 \
  --set cam.max_base_radius_m=0.075 -o "$dir/design" > /dev/null
echo $? > "$dir/design.rc"
python3 - "$dir" <<'PY'
import json, os, sys
d = sys.argv[1]
merged, whole = (json.load(open(f"{d}/{n}.json")) for n in ("merged", "whole"))
assert merged["cells"] == whole["cells"], "merged shards differ from the whole grid"
assert merged["front"] == whole["front"], "the fronts differ"
front, cells = whole["front"], whole["cells"]
assert len(cells) == 4 and len(front) == 4, (len(cells), len(front))
assert [(c["alpha_max_deg"], c["max_pivot_distance_m"]) for c in cells] == [(45, 0.26), (45, 0.5), (50, 0.26), (50, 0.5)]
assert any(r["passed"] for r in front), [r.get("failure") for r in front]
for r in front:
    if not r["passed"]:
        continue
    assert r["max_pressure_angle_deg"] <= r["alpha_max_deg"] + 0.01, r
    assert r["pivot_distance_m"] <= r["max_pivot_distance_m"] and r["base_radius_m"] <= r["max_base_radius_m"], r
    src = [c for c in cells if (c["alpha_max_deg"], c["max_pivot_distance_m"], c["max_base_radius_m"]) ==
           (r["designed_alpha_max_deg"], r["designed_max_pivot_distance_m"], r["designed_max_base_radius_m"])]
    assert len(src) == 1 and src[0]["passed"], r
    own = (r["alpha_max_deg"], r["max_pivot_distance_m"], r["max_base_radius_m"])
    assert r["carried"] == (own != (src[0]["alpha_max_deg"], src[0]["max_pivot_distance_m"], src[0]["max_base_radius_m"])), r
    for k in ("sum_distance_m", "pivot_distance_m", "base_radius_m", "b_over_a", "gamma_deg"):
        assert r[k] == src[0][k], (k, r, src[0])
    # No design of the grid meeting this cell's bounds has a smaller J.
    for c in cells:
        if c["passed"] and c["max_pressure_angle_deg"] <= r["alpha_max_deg"] + 0.01 and \
           c["pivot_distance_m"] <= r["max_pivot_distance_m"] and c["base_radius_m"] <= r["max_base_radius_m"]:
            assert r["sum_distance_m"] <= c["sum_distance_m"], (r, c)
# Monotone: a looser cell never has a larger J, nor fails where a tighter one passed.
for a in front:
    for b in front:
        if b["alpha_max_deg"] >= a["alpha_max_deg"] and b["max_pivot_distance_m"] >= a["max_pivot_distance_m"] and \
           b["max_base_radius_m"] >= a["max_base_radius_m"] and a["passed"]:
            assert b["passed"] and b["sum_distance_m"] <= a["sum_distance_m"], (a, b)
# Each cell's own design is marked non-dominated or not, consistently.
for c in cells:
    if not c["passed"]:
        continue
    beaten = any(o["passed"] and all(o[k] <= c[k] for k in ("sum_distance_m", "max_pressure_angle_deg", "pivot_distance_m", "base_radius_m"))
                 and any(o[k] < c[k] for k in ("sum_distance_m", "max_pressure_angle_deg", "pivot_distance_m", "base_radius_m")) for o in cells)
    assert c["non_dominated"] == (not beaten), c
# The published designs are held against the grid (H = 1.75 m, the default follower).
assert len(whole["references"]) == 9 and whole["references"][0]["label"].startswith("dissertation"), whole["references"][:1]
built = whole["references"][0]["matched_or_beaten_by"]
assert built is not None and built["sum_distance_m"] <= 0.118 and built["pivot_distance_m"] <= 0.291, built
# The cell (50 deg, 0.26 / 0.075 m) is what synth design makes with those bounds.
cell = cells[2]
rc = int(open(f"{d}/design.rc").read())
if cell["passed"]:
    assert rc == 0, "synth design failed where the tradeoff cell passed"
    dj = json.load(open(f"{d}/design/design.json"))
    # (design.json's linkage document gives 12 digits)
    assert abs(dj["linkage"]["fit"]["sum_distance_m"] - cell["sum_distance_m"]) < 1e-10, (dj["linkage"]["fit"], cell)
    assert abs(dj["cam"]["cam"]["pivot_distance_m"] - cell["pivot_distance_m"]) < 1e-10, (dj["cam"]["cam"], cell)
else:
    assert rc == 3, ("synth design passed where the tradeoff cell failed", cell)
lines = open(f"{d}/merged.csv").read().splitlines()
assert lines[0].startswith("alpha_max_deg,max_pivot_distance_m,max_base_radius_m,passed,sum_distance_m") and len(lines) == 5, lines[:2]
assert os.path.getsize(f"{d}/merged.html") > 10000
PY
[ $? -eq 0 ] || { echo "FAIL: tables"; exit 1; }
grep -q "dissertation's built machine" "$dir/merged.txt" || { echo "FAIL: the summary names no reference"; exit 1; }
# A shard is not a front: its report is refused before any design runs, and merge wants every shard.
if "$synth" tradeoff "${grid[@]}" --shard 1/2 --report "$dir/bad.html" 2> "$dir/err" > /dev/null; then echo "FAIL: a shard's report"; exit 1; fi
grep -q "needs the whole grid" "$dir/err" || { echo "FAIL: shard report message"; cat "$dir/err"; exit 1; }
if "$synth" tradeoff merge "$dir/s1.json" -o "$dir/bad.json" 2> "$dir/err" > /dev/null; then echo "FAIL: one shard of two merged"; exit 1; fi
grep -q "shard 2/2 is missing" "$dir/err" || { echo "FAIL: missing shard message"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/bad.json" ] && [ ! -e "$dir/bad.html" ] || { echo "FAIL: output written on error"; exit 1; }
echo "4 passed, 0 failed"
