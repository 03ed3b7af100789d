#!/usr/bin/env bash
# The GNU parallel recipe of docs/sweeps.md (sweep heights and sweep patients cut
# into two shards, run by two parallel workers, joined by sweep merge) gives
# the rows of the same sweep run whole.
set -u
synth=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
case "$(parallel --version 2>&1)" in
  *"GNU parallel"*) ;;
  *) echo "FAIL: GNU parallel not found (bootstrap test installs Debian's parallel)"; exit 1 ;;
esac
cd "$dir" || exit 1
# Small designs: three patients each, a short search, the stages one after the other.
cheap=(--config "$here/../../data/design-sequential.json" --set linkage.starts=20 --set linkage.refine=1 --set cam.samples=720 -q)
printf 'id,thigh_m,shank_m\nward-3,0.41,0.44\nward-1,0.38,0.37\nclinic-7,0.46,0.45\n' > patients.csv

"$synth" sweep heights --from 1.6 --to 1.9 --step 0.15 "${cheap[@]}" -o whole-heights.json > /dev/null || { echo "FAIL: whole sweep heights"; exit 1; }
parallel -j2 "$synth" sweep heights --from 1.6 --to 1.9 --step 0.15 "${cheap[@]}" --shard {}/2 -o shard-{}.json ::: 1 2 > parallel.log ||
  { echo "FAIL: parallel sweep heights"; exit 1; }
"$synth" sweep merge shard-*.json -o heights.json > /dev/null || { echo "FAIL: merge of the heights shards"; exit 1; }

"$synth" sweep patients patients.csv "${cheap[@]}" -o whole-patients.json > /dev/null || { echo "FAIL: whole sweep patients"; exit 1; }
parallel -j2 "$synth" sweep patients patients.csv "${cheap[@]}" --shard {}/2 -o patients-{}.json ::: 1 2 >> parallel.log ||
  { echo "FAIL: parallel sweep patients"; exit 1; }
"$synth" sweep merge patients-*.json -o patients.json --csv patients-merged.csv > /dev/null || { echo "FAIL: merge of the patients shards"; exit 1; }

python3 - <<'PY' || exit 1
import json
def load(n):
    return json.load(open(n))
failures = []
for kind, whole, merged, shards, count in (("heights", "whole-heights.json", "heights.json", ("shard-1.json", "shard-2.json"), 3),
                                           ("patients", "whole-patients.json", "patients.json", ("patients-1.json", "patients-2.json"), 3)):
    w, m = load(whole), load(merged)
    parts = [load(s) for s in shards]
    if len(w["rows"]) != count: failures.append(f"{kind}: the whole run has {len(w['rows'])} rows, not {count}")
    # Each shard ran its own slice (2 + 1 designs), and both workers' rows together are the whole run's.
    if sorted(len(p["rows"]) for p in parts) != [1, 2]: failures.append(f"{kind}: shard sizes {[len(p['rows']) for p in parts]}")
    if m["rows"] != w["rows"]: failures.append(f"{kind}: the merged rows differ from the whole run's")
    strip = lambda i: {k: v for k, v in i.items() if k != "shard"}
    if strip(m["input"]) != strip(w["input"]): failures.append(f"{kind}: the merged input differs from the whole run's")
    if not all(r["passed"] for r in w["rows"]): failures.append(f"{kind}: {[r.get('failure') for r in w['rows']]}")
p = load("whole-patients.json")
if [r["id"] for r in p["rows"]] != ["ward-3", "ward-1", "clinic-7"]: failures.append(f"patients: rows not in the file's order: {[r['id'] for r in p['rows']]}")
for r in p["rows"]:
    if abs(r["height_m"] - (r["thigh_m"] + r["shank_m"]) / 0.491) > 1e-12: failures.append(f"patients: {r['id']} height {r['height_m']}")
# Patients of measured legs: a longer shank than thigh is not a scaled Winter leg, so the shapes differ.
e = [r["e_over_a"] for r in p["rows"]]
if max(e) - min(e) < 0.05: failures.append(f"patients: the same linkage shape for different leg proportions: {e}")
csv = open("patients-merged.csv").read().splitlines()
if not csv[0].startswith("id,height_m,thigh_m,shank_m,passed") or [l.split(",")[0] for l in csv[1:]] != ["ward-3", "ward-1", "clinic-7"]:
    failures.append(f"patients: merged CSV {csv[:2]}")
for f in failures: print("FAIL:", f)
raise SystemExit(1 if failures else 0)
PY
echo "2 passed, 0 failed"
