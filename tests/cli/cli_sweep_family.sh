#!/usr/bin/env bash
# synth sweep patients --family: each patient's size (the interval holding
# its height, to the family's half step) and that size's settings at the
# nearest height of its table, in the JSON rows, the CSV and a merge of
# shards; a real synth family document read as one; a document that is not
# a family refused (exit 2 naming the field, nothing written).
set -u
synth=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
cheap=(--config "$here/../../data/design-sequential.json" --set linkage.starts=20 --set linkage.refine=1 -q)
ok() { if "$@"; then pass=$((pass+1)); else echo "FAIL ($*)"; fail=$((fail+1)); fi; }

# Two sizes, each setting a function of its table's height (so a wrong row is seen).
python3 - "$dir/family.json" <<'PY'
import json, sys
def size(a, b, hs):
    return {"from_m": a, "to_m": b, "heights": [{"height_m": h, "settings": {"pivot_x_m": 0.2 + h / 10, "pivot_y_m": -h / 8}} for h in hs]}
json.dump({"range": {"from_m": 1.6, "to_m": 1.64, "step_m": 0.01},
           "sizes": [size(1.6, 1.62, [1.6, 1.61, 1.62]), size(1.63, 1.64, [1.63, 1.64])]}, open(sys.argv[1], "w"))
PY
printf 'id,height_m\nlow,1.596\nmid,1.612\nedge,1.626\ntall,1.80\n' > "$dir/patients.csv"
ok "$synth" sweep patients "$dir/patients.csv" "${cheap[@]}" --family "$dir/family.json" -o "$dir/all.json" --csv "$dir/all.csv" > /dev/null
for k in 1 2; do
  ok "$synth" sweep patients "$dir/patients.csv" "${cheap[@]}" --family "$dir/family.json" --shard $k/2 -o "$dir/s$k.json" > /dev/null
done
ok "$synth" sweep merge -q "$dir/s1.json" "$dir/s2.json" -o "$dir/merged.json" --csv "$dir/merged.csv" > /dev/null
ok python3 - "$dir" <<'PY'
import csv, json, sys
d = sys.argv[1]
family = json.load(open(d + "/family.json"))
doc = json.load(open(d + "/all.json"))
want = {"low": (1, 1.60), "mid": (1, 1.61), "edge": (2, 1.63), "tall": ("none", None)}
names = ["size", "size_from_m", "size_to_m", "settings_height_m", "setting_pivot_x_m", "setting_pivot_y_m"]
assert doc["columns"][-6:] == names, doc["columns"]
assert doc["input"]["family"]["columns"] == names
for r in doc["rows"]:
    size, at = want[r["id"]]
    assert r["size"] == size, (r["id"], r["size"])
    if size == "none":
        assert all(r[k] is None for k in names[1:]), r
        continue
    s = family["sizes"][size - 1]
    row = [h for h in s["heights"] if h["height_m"] == at][0]
    assert (r["size_from_m"], r["size_to_m"], r["settings_height_m"]) == (s["from_m"], s["to_m"], at), r
    assert r["setting_pivot_x_m"] == row["settings"]["pivot_x_m"] and r["setting_pivot_y_m"] == row["settings"]["pivot_y_m"], r
    assert r["passed"], r
table = list(csv.DictReader(open(d + "/all.csv")))
assert [t["size"] for t in table] == ["1", "1", "2", "none"], table
assert float(table[2]["setting_pivot_x_m"]) == doc["rows"][2]["setting_pivot_x_m"] and table[3]["setting_pivot_x_m"] == ""
merged = json.load(open(d + "/merged.json"))
assert merged["rows"] == doc["rows"] and merged["columns"] == doc["columns"]
assert open(d + "/merged.csv").read() == open(d + "/all.csv").read()
PY

# A real family document (one cheap size over 1.74-1.75): its settings table read as it is.
cat > "$dir/cheap.json" <<'JSON'
{"linkage": {"starts": 20, "cam_aware": false}, "timing": {"degree": 24},
 "cam": {"alpha_max_deg": 60, "max_pivot_distance_m": 0.6, "max_base_radius_m": null, "samples": 1800}}
JSON
ok "$synth" family -q --from 1.74 --to 1.75 --config "$dir/cheap.json" -o "$dir/real.json" > /dev/null
printf 'id,height_m\nr,1.748\n' > "$dir/one.csv"
ok "$synth" sweep patients "$dir/one.csv" "${cheap[@]}" --family "$dir/real.json" -o "$dir/one.json" > /dev/null
ok python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
f, r = json.load(open(d + "/real.json")), json.load(open(d + "/one.json"))["rows"][0]
s = f["sizes"][0]
h = min(s["heights"], key=lambda h: abs(h["height_m"] - 1.748))
assert h["height_m"] == 1.75 and r["size"] == 1 and r["settings_height_m"] == 1.75, r
for k, v in h["settings"].items():
    assert r["setting_" + k] == v, (k, r)
PY

# Not a family: exit 2, one line naming the file and field, nothing written.
refused() {  # refused NEEDLE PYTHON-EDIT (of a copy of family.json, d)
  python3 - "$dir/family.json" "$dir/bad.json" "$2" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(d, open(sys.argv[2], "w"))
PY
  rm -f "$dir/out.json"
  "$synth" sweep patients "$dir/patients.csv" "${cheap[@]}" --family "$dir/bad.json" -o "$dir/out.json" > /dev/null 2> "$dir/stderr"
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -q -- "$1" "$dir/stderr" || [ "$(wc -l < "$dir/stderr")" -ne 1 ] || [ -e "$dir/out.json" ]; then
    echo "FAIL (refused: $1): exit $rc"; cat "$dir/stderr"; fail=$((fail+1))
  else pass=$((pass+1)); fi
}
refused "bad.json: sizes = \[\]: must be a non-empty list" 'd["sizes"] = []'
refused "bad.json: sizes: missing: not a synth family document" 'd = {"heights": d["sizes"][0]["heights"]}'
refused "bad.json: sizes\[1\].from_m = 1.62.*previous size" 'd["sizes"][1]["from_m"] = 1.62'
refused "bad.json: sizes\[0\].to_m = \"x\": must be a finite number" 'd["sizes"][0]["to_m"] = "x"'
refused "bad.json: sizes\[1\].heights\[0\].settings.pivot_y_m: missing" 'del d["sizes"][1]["heights"][0]["settings"]["pivot_y_m"]'
refused "bad.json: sizes\[0\].heights = null: must be the size" 'del d["sizes"][0]["heights"]'
rm -f "$dir/out.json"
"$synth" sweep patients "$dir/patients.csv" "${cheap[@]}" --family "$dir/nothing.json" -o "$dir/out.json" > /dev/null 2> "$dir/stderr"
if [ $? -ne 2 ] || ! grep -q -- "^synth: --family = $dir/nothing.json: cannot open file" "$dir/stderr" || [ -e "$dir/out.json" ]; then
  echo "FAIL (a missing --family file)"; cat "$dir/stderr"; fail=$((fail+1))
else pass=$((pass+1)); fi
# Shards of different families do not merge.
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["input"]["family"]["file"] = "other.json"; json.dump(d, open(sys.argv[2], "w"))' \
  "$dir/s2.json" "$dir/o2.json"
if "$synth" sweep merge -q "$dir/s1.json" "$dir/o2.json" -o "$dir/out.json" 2> "$dir/stderr" > /dev/null || ! grep -q "input.family" "$dir/stderr"; then
  echo "FAIL (shards of two families merged)"; cat "$dir/stderr"; fail=$((fail+1))
else pass=$((pass+1)); fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
