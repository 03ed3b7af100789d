#!/usr/bin/env bash
# synth sweep heights: the same table with 1 or 2 jobs, and from two shards merged.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# The stages one after the other (a short run: four sweeps of three designs;
# the cam-aware design is tested by cli_codesign and design_command_test).
common=(--from 1.37 --to 2.13 --step 0.38 --config "$(dirname "$0")/../../data/design-sequential.json"
        --set linkage.starts=30 --set linkage.refine=2 -q)
"$synth" sweep heights "${common[@]}" --jobs 1 -o "$dir/one.json" > /dev/null || { echo "FAIL: sweep, 1 job"; exit 1; }
"$synth" sweep heights "${common[@]}" --jobs 2 -o "$dir/two.json" --csv "$dir/two.csv" > /dev/null || { echo "FAIL: sweep, 2 jobs"; exit 1; }
"$synth" sweep heights "${common[@]}" --shard 1/2 -o "$dir/s1.json" > /dev/null || { echo "FAIL: shard 1/2"; exit 1; }
"$synth" sweep heights "${common[@]}" --shard 2/2 -o "$dir/s2.json" > /dev/null || { echo "FAIL: shard 2/2"; exit 1; }
"$synth" sweep merge "$dir/s2.json" "$dir/s1.json" -o "$dir/merged.json" > /dev/null || { echo "FAIL: merge"; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
one, two, merged = (json.load(open(f"{d}/{n}.json")) for n in ("one", "two", "merged"))
assert len(one["rows"]) == 3, one["rows"]
assert one["rows"] == two["rows"], "1 and 2 jobs differ"
assert one["rows"] == merged["rows"], "merged shards differ from the whole sweep"
assert one["input"]["mode"] == merged["input"]["mode"] == "similar", (one["input"]["mode"], merged["input"]["mode"])
assert all(r["passed"] for r in one["rows"]), [r.get("failure") for r in one["rows"]]
# Scale: the gait path scales with H, so the shape parameters do not change.
for k in ("b_over_a", "c_over_a", "d_over_a", "e_over_a", "gamma_deg"):
    v = [r[k] for r in one["rows"]]
    assert max(v) - min(v) < 1e-3 * max(abs(x) for x in v), (k, v)
lines = open(f"{d}/two.csv").read().splitlines()
assert lines[0].startswith("height_m,thigh_m") and len(lines) == 4, lines[:2]
PY
[ $? -eq 0 ] || { echo "FAIL: tables"; exit 1; }
if "$synth" sweep merge "$dir/s1.json" "$dir/s1.json" -o "$dir/bad.json" 2> "$dir/err" > /dev/null; then
  echo "FAIL: merging a shard twice was accepted"; exit 1
fi
grep -q "input.shard = 1/2: is also the shard of" "$dir/err" || { echo "FAIL: merge error message"; cat "$dir/err"; exit 1; }
echo "5 passed, 0 failed"
