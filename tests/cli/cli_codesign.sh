#!/usr/bin/env bash
# The default design is a machine a workshop could build: the linkage is
# designed for its cam, and the exact stages confirm the cam at the
# dissertation's limits (alpha_max 50 deg, pivot distance <= 0.291 m, base
# radius <= 0.086 m) with a better path than the hand-tuned lag limits
# (J 0.058-0.059 m): J <= 0.055 m at H = 1.75 m, every check passing.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$synth" design -q --json -o "$dir/d" > "$dir/design.json" || { echo "FAIL: synth design (defaults)"; exit 1; }
python3 - "$dir/design.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
cam, sim, fit = d["cam"]["cam"], d["cam"]["simulation"], d["linkage"]["fit"]
checks = {(c["stage"], c["check"]): c for c in d["checks"]}
failures = []
def want(ok, what):
    if not ok: failures.append(what)
want(d["passed"] and all(c["pass"] or not c["enforced"] for c in d["checks"]), "every enforced check passes")
want(("cam", "base_radius_max_m") in checks, "the base radius bound is a check")
want(fit["sum_distance_m"] <= 0.055, f"J {fit['sum_distance_m']} <= 0.055 m")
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
planet = [g for g in m["gears"] if g["gear"] == "planet"][0]
reach = planet["from_pivot_m"] + planet["pitch_radius_m"]
f = m["footprint_m"]
want(abs(planet["from_pivot_m"] - cam["pivot_distance_m"]) < 1e-12, "the planet gear carries the cam")
want(f["x_min"] <= ax - reach + 1e-6 and f["x_max"] >= ax + reach - 1e-6 and f["y_min"] <= ay - reach + 1e-6
     and f["y_max"] >= ay + reach - 1e-6, "the footprint holds the planet gear's sweep")
want(min(m["width_m"], m["height_m"]) >= 2 * m["cam_max_radius_m"], "the footprint holds the cam")
want(abs(m["cam_swept_radius_m"] - cam["pivot_distance_m"] - cam["max_profile_radius_m"]) < 1e-12, "the cam stays within pivot distance + largest radius")
print(f"J {fit['sum_distance_m']:.4f} m, cam {cam['direction']}: pivot {cam['pivot_distance_m']:.4f} m, "
      f"base {cam['base_radius_m']:.4f} m, max pressure angle {cam['max_pressure_angle_deg']:.3f} deg")
if failures:
    print("FAIL: " + "; ".join(failures)); sys.exit(1)
PY
[ $? -eq 0 ] || exit 1
echo "1 passed, 0 failed"
