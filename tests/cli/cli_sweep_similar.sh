#!/usr/bin/env bash
# synth sweep heights by similarity against --independent: every design
# passes, the same shape, and J no worse than the independent search's at
# any height (relative tolerance 1e-6); shards of either mode do not merge
# with the other's; across leg proportions, designs carried from the root.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
common=(--from 1.37 --to 2.13 --step 0.76 --config "$(dirname "$0")/../../data/design-sequential.json"
        --set linkage.starts=20 --set linkage.refine=2 --set linkage.objective=sum)
"$synth" sweep heights "${common[@]}" -o "$dir/similar.json" > /dev/null 2> "$dir/err" || { echo "FAIL: similar sweep"; cat "$dir/err"; exit 1; }
grep -q "designs: 1 scaled from their anchor and re-checked, 0 carried across leg proportions from the root, 1 searched$" "$dir/err" || { echo "FAIL: summary"; cat "$dir/err"; exit 1; }
"$synth" sweep heights "${common[@]}" -q --independent -o "$dir/independent.json" > /dev/null || { echo "FAIL: independent sweep"; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
sim, ind = (json.load(open(f"{d}/{n}.json")) for n in ("similar", "independent"))
assert sim["input"]["mode"] == "similar" and ind["input"]["mode"] == "independent"
assert len(sim["rows"]) == len(ind["rows"]) == 2
for s, i in zip(sim["rows"], ind["rows"]):
    assert s["height_m"] == i["height_m"] and s["passed"] and i["passed"], (s, i)
    assert s["sum_distance_m"] <= i["sum_distance_m"] * (1 + 1e-6), (s["height_m"], s["sum_distance_m"], i["sum_distance_m"])
    # The same basin: the shape within the independent search's own spread
    # (2.6 % in c / a at 20 starts since the reach is held at every crank angle).
    for k in ("b_over_a", "c_over_a", "d_over_a", "e_over_a", "gamma_deg"):
        assert abs(s[k] - i[k]) < 0.04 * abs(i[k]), (k, s[k], i[k])
# Scaled copies: J / H and the shape the anchor's to rounding.
jh = [r["sum_distance_m"] / r["height_m"] for r in sim["rows"]]
assert max(jh) - min(jh) < 1e-9 * max(jh), jh
for k in ("b_over_a", "gamma_deg", "timing_lag_range_deg", "pivot_distance_m"):
    v = [r[k] for r in sim["rows"]]
    assert max(v) - min(v) < 1e-7 * max(abs(x) for x in v), (k, v)
PY
[ $? -eq 0 ] || { echo "FAIL: tables"; exit 1; }
"$synth" sweep heights "${common[@]}" -q --independent --shard 1/2 -o "$dir/i1.json" > /dev/null || { echo "FAIL: shard"; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
doc = json.load(open(f"{d}/similar.json"))
doc["input"]["shard"] = "2/2"
json.dump(doc, open(f"{d}/s2.json", "w"))
PY
if "$synth" sweep merge "$dir/i1.json" "$dir/s2.json" -o "$dir/bad.json" 2> "$dir/err" > /dev/null; then
  echo "FAIL: shards of the two modes merged"; exit 1
fi
grep -q "input.mode" "$dir/err" || { echo "FAIL: merge error message"; cat "$dir/err"; exit 1; }
# Leg proportions: the root (thigh / H 0.245) searched, the other two carried
# across proportions, every check passed, J no worse than the independent
# search's beyond its own noise (1e-3), and two shards merge to the same rows.
legs=(--from 1.75 --to 1.75 --step 0.01 --thigh-ratio 0.235:0.255:0.01 --config "$(dirname "$0")/../../data/design-sequential.json"
      --set linkage.starts=20 --set linkage.refine=2 --set linkage.objective=sum)
"$synth" sweep heights "${legs[@]}" -o "$dir/legs.json" > /dev/null 2> "$dir/err" || { echo "FAIL: proportion sweep"; cat "$dir/err"; exit 1; }
grep -q "designs: 0 scaled from their anchor and re-checked, 2 carried across leg proportions from the root, 1 searched$" "$dir/err" \
  || { echo "FAIL: proportion summary"; cat "$dir/err"; exit 1; }
"$synth" sweep heights "${legs[@]}" -q --independent -o "$dir/legs-independent.json" > /dev/null || { echo "FAIL: independent proportion sweep"; exit 1; }
for k in 1 2; do
  "$synth" sweep heights "${legs[@]}" -q --shard $k/2 -o "$dir/legs-$k.json" > /dev/null || { echo "FAIL: proportion shard $k"; exit 1; }
done
"$synth" sweep merge "$dir/legs-1.json" "$dir/legs-2.json" -o "$dir/legs-merged.json" > /dev/null || { echo "FAIL: merge"; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
car, ind, merged = (json.load(open(f"{d}/{n}.json"))["rows"] for n in ("legs", "legs-independent", "legs-merged"))
assert len(car) == len(ind) == 3
for c, i in zip(car, ind):
    assert c["thigh_m"] == i["thigh_m"] and c["passed"] and i["passed"], (c, i)
    assert c["sum_distance_m"] <= i["sum_distance_m"] * (1 + 1e-3), (c["thigh_m"], c["sum_distance_m"], i["sum_distance_m"])
assert merged == car, "shards differ from the whole sweep"
PY
[ $? -eq 0 ] || { echo "FAIL: proportion tables"; exit 1; }
echo "5 passed, 0 failed"
