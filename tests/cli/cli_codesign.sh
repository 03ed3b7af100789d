#!/usr/bin/env bash
# The default design is a machine a workshop could build: the linkage is
# designed for its cam, and the exact stages confirm the cam at the
# dissertation's limits (alpha_max 50 deg, pivot distance <= 0.291 m, base
# radius <= 0.086 m) with a better path than the hand-tuned lag limits
# (J 0.058-0.059 m): J <= 0.0555 m at H = 1.75 m (0.0536 at the old pitch
# radius floor 1.1; the default floor 2 costs 3 %, docs/results.md), every
# check passing. The cam's convex pitch radius is at least twice the
# roller's, from the pitch curve's points alone, and its gears are whole
# teeth of an ISO 54 module whose centre distance is the pivot distance.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$synth" design -q --json -o "$dir/d" > "$dir/design.json" || { echo "FAIL: synth design (defaults)"; exit 1; }
python3 - "$dir/design.json" "$dir/d/bom.csv" <<'PY'
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
cam, sim, fit = d["cam"]["cam"], d["cam"]["simulation"], d["linkage"]["fit"]
checks = {(c["stage"], c["check"]): c for c in d["checks"]}
failures = []
def want(ok, what):
    if not ok: failures.append(what)
want(d["passed"] and all(c["pass"] or not c["enforced"] for c in d["checks"]), "every enforced check passes")
want(("cam", "base_radius_max_m") in checks, "the base radius bound is a check")
want(fit["sum_distance_m"] <= 0.0555, f"J {fit['sum_distance_m']} <= 0.0555 m")
want(cam["alpha_max_deg"] == 50 and cam["max_pressure_angle_deg"] <= 50.01, f"pressure angle {cam['max_pressure_angle_deg']} <= 50 deg")
want(cam["pivot_distance_m"] <= 0.291, f"pivot distance {cam['pivot_distance_m']} <= 0.291 m")
want(0 < cam["base_radius_m"] <= 0.086, f"base radius {cam['base_radius_m']} in (0, 0.086] m")
want(not cam["undercut"], "no undercut")
t = d["linkage"]["transmission_angle_deg"]
want(30 - 1e-6 <= t["min"] and t["max"] <= 150 + 1e-6, f"transmission {t} within [30, 150] deg")
want(d["config"]["linkage"]["max_lag_range_deg"] <= 0, "no lag limit: the cam's conditions act in the linkage problem")
want(d["timing"]["timing"]["degree"] == d["linkage"]["input"]["cam_aware"]["harmonics"], "the timing is the fit the proxy assumed")
m = d["machine"]
want(m["cam_max_radius_m"] == cam["max_profile_radius_m"], "design.json gives the cam's largest radius")
# The planet gear's centre circles the crank pivot at the pivot distance: the footprint holds its sweep.
ax, ay = d["linkage"]["linkage"]["crank_pivot_m"]
train = d["cam"]["gear_train"]
planet = [g for g in train["gears"] if g["gear"] == "planet"][0]
reach = planet["from_pivot_m"] + planet["pitch_radius_m"]
f = m["footprint_m"]
want(abs(planet["from_pivot_m"] - cam["pivot_distance_m"]) < 1e-12, "the planet gear carries the cam")
want(f["x_min"] <= ax - reach + 1e-6 and f["x_max"] >= ax + reach - 1e-6 and f["y_min"] <= ay - reach + 1e-6
     and f["y_max"] >= ay + reach - 1e-6, "the footprint holds the planet gear's sweep")
# Gears: whole teeth, a module of the series, each mesh at m (z1 + z2) / 2,
# the train's centres (sun at the pivot) the simulated pivot distance apart.
want(train["module_mm"] in (1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10), f"module {train['module_mm']} mm is ISO 54's")
gears = train["gears"]
want(all(isinstance(g["teeth"], int) and g["teeth"] >= 17 for g in gears), "whole teeth, at least 17")
want(gears[0]["teeth"] == gears[-1]["teeth"], "sun and planet alike: the ratio of Table 3.4 exactly")
mod = train["module_mm"] / 1000
for a, b, mesh in zip(gears, gears[1:], train["meshes"]):
    apart = math.hypot(b["from_pivot_m"] - a["from_pivot_m"], b["across_m"] - a["across_m"])
    want(abs(apart - mod * (a["teeth"] + b["teeth"]) / 2) < 1e-9, f"{mesh['mesh']} at its standard centre distance")
cx, cy = cam["center_m"]
want(abs(math.hypot(cx, cy) - planet["from_pivot_m"]) < 1e-6 and gears[0]["from_pivot_m"] == 0,
     "the gears' centre distance is the simulated pivot distance")
# The pitch curve's least convex radius from its points (circles through neighbours).
pts = [tuple(p) for p in cam["pitch_curve_m"]]
area = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]))
least = math.inf
for (ax_, ay_), (bx, by), (qx, qy) in zip(pts[-1:] + pts[:-1], pts, pts[1:] + pts[:1]):
    cross = (bx - ax_) * (qy - by) - (by - ay_) * (qx - bx)
    if cross * area > 0:
        least = min(least, math.dist((ax_, ay_), (bx, by)) * math.dist((bx, by), (qx, qy)) * math.dist((qx, qy), (ax_, ay_)) / (2 * abs(cross)))
want(least >= 2 * cam["roller_radius_m"] * (1 - 1e-3), f"convex pitch radius {least} >= 2 x the roller's {cam['roller_radius_m']}")
want(min(m["width_m"], m["height_m"]) >= 2 * m["cam_max_radius_m"], "the footprint holds the cam")
want(abs(m["cam_swept_radius_m"] - cam["pivot_distance_m"] - cam["max_profile_radius_m"]) < 1e-12, "the cam stays within pivot distance + largest radius")
# The bill of materials, read from bom.csv: both legs' moving parts weigh the machine the dynamics moved.
rows = list(csv.DictReader(open(sys.argv[2])))
moving = sum(float(r["mass_kg"]) * int(r["quantity"]) for r in rows if r["moving"] == "yes")
one_leg = d["dynamics"]["machine"]["one_leg_kg"]
want(abs(moving - 2 * one_leg) <= 1e-9 * moving, f"bom.csv moving mass {moving} kg = 2 x one leg's {one_leg} kg")
want(len(rows) == len(d["dynamics"]["bill_of_materials"]["lines"]), "bom.csv has every line of design.json's")
named = {r["part"] for r in rows}
want({g["gear"] + " gear" for g in gears} <= named and {"cam", "coupler", "rocker", "spring"} <= named, "bom.csv names every gear and link")
want(all(r["mass_kg"] or r["material"] == "bought" for r in rows), "every made part has a mass")
print(f"J {fit['sum_distance_m']:.4f} m, cam {cam['direction']}: pivot {cam['pivot_distance_m']:.4f} m, "
      f"base {cam['base_radius_m']:.4f} m, max pressure angle {cam['max_pressure_angle_deg']:.3f} deg")
if failures:
    print("FAIL: " + "; ".join(failures)); sys.exit(1)
PY
[ $? -eq 0 ] || exit 1
echo "1 passed, 0 failed"
