#!/usr/bin/env bash
# synth adjustable and synth family on a cheap configuration: one machine
# serving neighbouring heights (every check passed at each, the linkage
# shared but for the hip setting, one cam), and a family whose sizes cover
# the range with no gap or overlap; and both runs' --report pages, built
# from the very document -o writes.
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

# page NAME VARIABLE DOCUMENT HTML PYTHON-ASSERTIONS: a complete, self-contained
# page whose inlined data (window.VARIABLE, d) is the document itself.
page() {
  if python3 - "$2" "$3" "$4" <<PY
import json, re, sys
var, j, html = sys.argv[1], json.load(open(sys.argv[2])), open(sys.argv[3]).read()
assert html.startswith("<!DOCTYPE html>") and html.rstrip().endswith("</body></html>"), "not a whole page"
assert not re.search(r'(src|href)="?(https?:)?//', html), "fetches something"
m = re.search(r"window\.%s = (.*?);\n" % var, html)
assert m, "no inlined document"
d = json.loads(m.group(1).replace("<\\\\/", "</"))
assert d == j, "the page's data is not the -o document"
ids = re.findall(r'class="figure" id="([^"]*)"', html)
$5
PY
  then pass=$((pass+1)); else echo "FAIL ($1)"; fail=$((fail+1)); fi
}

run() {  # run COMMAND ARGS...: exit 0 expected
  if "$synth" "$@" -q --config "$dir/cheap.json" > "$dir/stdout"; then pass=$((pass+1)); else echo "FAIL ($*): exit $?"; fail=$((fail+1)); fi
}

run adjustable --from 1.74 --to 1.76 -o "$dir/adj.json" --report "$dir/adj.html"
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
page "the adjustable page" SYNTH_ADJUSTABLE "$dir/adj.json" "$dir/adj.html" '
assert ids == ["fig-fit", "fig-margins", "fig-settings", "fig-machine-low", "fig-machine-high"], ids
assert "<table id=\"settings\">" in html and "<table id=\"failures\">" in html
# The per-height optimum: the design at the nominal height, no worse there than the machine.
o = d["per_height_optimum"]
assert o["height_m"] == 1.75 and 0 < o["J_over_H"] <= d["heights"][1]["J_over_H"] + 1e-12, o
# The machine drawn at the lowest and the highest setting only, each with its own hip setting.
hs = d["heights"]
assert "drawing" in hs[0] and "drawing" in hs[-1] and "drawing" not in hs[1]
for h in (hs[0], hs[-1]):
    arm = h["drawing"]["machine"]["frames"][0]["right"]["arm"][0]
    pivot = h["linkage"]["crank_pivot_m"]
    assert abs(arm["x"] - pivot[0]) < 2e-5 and abs(arm["y"] - pivot[1]) < 2e-5, (arm, pivot)
    legs = h["drawing"]["animation"]["frames"][0]["right"]["leg"]
    assert legs[0] == {"x": 0, "y": 0}, legs  # the hip at the origin
'

run family --from 1.74 --to 1.77 -o "$dir/family.json" --report "$dir/family.html"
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
page "the family page" SYNTH_FAMILY "$dir/family.json" "$dir/family.html" '
drawings = [f"fig-machine-{i}-{end}" for i in range(len(d["sizes"])) for end in ("low", "high")]
assert d["drawn"] and ids == ["fig-fit", "fig-margins", "fig-settings", "fig-sizes"] + drawings, ids
assert all("drawing" in s["heights"][k] for s in d["sizes"] for k in (0, -1))  # each size at both ends
tables = re.findall(r"<table id=\"settings-(\d+)\">", html)
assert tables == [str(i) for i in range(len(d["sizes"]))], tables  # one settings table per size
assert d["per_height_optimum"]["height_m"] == d["design_height_m"] == 1.755  # the middle of the range
'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
