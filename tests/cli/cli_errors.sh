#!/usr/bin/env bash
# Bad input: one clear line naming the field, exit status 2, no output file.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
expect_error() {  # expect_error NEEDLE SUBCOMMAND ARGS...
  local needle=$1; shift
  local cmd=("$1"); shift
  if [ "${cmd[0]}" = sweep ] || [ "${cmd[0]}" = accel ]; then cmd+=("$1"); shift; fi
  if [ "${cmd[0]}" = tradeoff ] && [ -n "${1:-}" ] && [ "${1#-}" = "$1" ]; then cmd+=("$1"); shift; fi  # merge (or a misspelling)
  local out="$dir/out.json" a
  rm -f "$out"
  for a in "$@"; do [ "$a" = -o ] && out=""; done  # the case gives its own -o
  "$synth" "${cmd[@]}" -q ${out:+-o "$out"} "$@" >"$dir/stdout" 2>"$dir/stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL ($*): exit $rc, expected 2"; fail=$((fail+1)); return; fi
  if ! grep -q -- "$needle" "$dir/stderr"; then echo "FAIL ($*): stderr lacks '$needle':"; cat "$dir/stderr"; fail=$((fail+1)); return; fi
  if [ "$(wc -l < "$dir/stderr")" -ne 1 ]; then echo "FAIL ($*): more than one line on stderr"; cat "$dir/stderr"; fail=$((fail+1)); return; fi
  if [ -n "$out" ] && { [ -e "$out" ] || compgen -G "$(dirname "$out")/.$(basename "$out").synth-*" > /dev/null; }; then echo "FAIL ($*): output file written"; fail=$((fail+1)); return; fi
  pass=$((pass+1))
}
printf 'hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\n20,5,5,4\n10,5,x,4\n' > "$dir/bad.csv"
printf '0,0\n1,0\n1,1\n0,1\n' > "$dir/four.csv"
printf '0,0\n1,0\n1,oops\n0,1\n0.5,2\n' > "$dir/badpts.csv"
printf '{"hip_flexion_deg": {"mean": [1,2], "sd": [1,1]}}' > "$dir/short.json"

expect_error "--frobnicate" linkage --frobnicate
expect_error "--height" linkage --height abc
expect_error "--height = nan" linkage --height nan
expect_error "--height = 3" linkage --height 3
expect_error "--knee-margin = 0" linkage --knee-margin 0
expect_error "--pivot-region = floor:x" linkage --pivot-region floor:x
expect_error "--max-size = 200" linkage --max-size 200
expect_error "--height = 0.2" linkage --height 0.2
expect_error "--seed" linkage --seed 1.5
expect_error "--seed" linkage --seed -3
expect_error "--starts" linkage --starts 0
expect_error "--shank" linkage --thigh 0.4
expect_error "--pivot-region" linkage --pivot-region nowhere
expect_error "--objective" linkage --objective speed
expect_error "bad.csv:3 column knee_mean_deg" linkage --gait "$dir/bad.csv"
expect_error "short.json: knee_flexion_deg: missing" linkage --gait "$dir/short.json"
expect_error "--gait = $dir/missing.json" linkage --gait "$dir/missing.json"
expect_error "at least 5 distinct target points" linkage --points "$dir/four.csv"
expect_error "badpts.csv:3 y" linkage --points "$dir/badpts.csv"
expect_error "--open" linkage --open
# Found by fuzz_gait_json: a number too large for a double is a JSON error, not an internal one.
printf '{"hip_flexion_deg": {"mean": [3e612], "sd": [1]}}' > "$dir/overflow.json"
expect_error "overflow.json: not valid JSON" linkage --gait "$dir/overflow.json"

# synth timing
fixture=$(dirname "$0")/../data/linkage-H1.75.json
python3 - "$fixture" "$dir" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["linkage"]["crank_m"] = 0.5          # now the frame is the shortest link: not a crank-rocker
json.dump(d, open(sys.argv[2] + "/drag.json", "w"))
d = json.load(open(sys.argv[1]))
del d["linkage"]["rocker_m"]
json.dump(d, open(sys.argv[2] + "/norocker.json", "w"))
d = json.load(open(sys.argv[1]))
d["input"]["points_file"] = "path.csv"
json.dump(d, open(sys.argv[2] + "/points.json", "w"))
d = json.load(open(sys.argv[1]))
d["targets"][3]["target"]["x_m"] += 0.01
json.dump(d, open(sys.argv[2] + "/moved.json", "w"))
PY
printf '{"linkage": ' > "$dir/truncated.json"
expect_error "--linkage = $dir/missing.json: cannot open" timing --linkage "$dir/missing.json"
expect_error "not valid JSON" timing --linkage "$dir/truncated.json"
expect_error "is not a crank-rocker" timing --linkage "$dir/drag.json"
expect_error "linkage.rocker_m: missing" timing --linkage "$dir/norocker.json"
expect_error "input.points_file" timing --linkage "$dir/points.json"
expect_error "targets\[3\].target" timing --linkage "$dir/moved.json"
expect_error "--degree = 2: must be in 3..50" timing --linkage "$fixture" --degree 2
expect_error "--degree = 51" timing --linkage "$fixture" --degree 51
expect_error "--follower-degree = 3: must be in 4..49" timing --linkage "$fixture" --follower-degree 3
expect_error "--degree-range = 9:5" timing --linkage "$fixture" --degree-range 9:5
expect_error "--degree-range = 5-9" timing --linkage "$fixture" --degree-range 5-9
expect_error "--basis" timing --linkage "$fixture" --basis spline
expect_error "--continuity" timing --linkage "$fixture" --continuity 4
expect_error "--pin-start-weight" timing --linkage "$fixture" --pin-start-weight -1
expect_error "--linkage" timing

# synth cam and synth sweep pressure
"$synth" timing -q --linkage "$fixture" -o "$dir/timing.json" > /dev/null || { echo "FAIL: timing fixture"; exit 1; }
timing="$dir/timing.json"
expect_error "--alpha-max = 0" cam --timing "$timing" --alpha-max 0
expect_error "--alpha-max = 95" cam --timing "$timing" --alpha-max 95
expect_error "--follower-length = -1" cam --timing "$timing" --follower-length -1
expect_error "--roller-ratio = 1" cam --timing "$timing" --roller-ratio 1
expect_error "--shaft-radius" cam --timing "$timing" --shaft-radius -0.01
expect_error "--timing = $dir/missing.json: cannot open" cam --timing "$dir/missing.json"
expect_error "not valid JSON" cam --timing "$dir/truncated.json"
expect_error "source_linkage: missing" cam --timing "$fixture"
expect_error "--direction" cam --timing "$timing" --direction up
expect_error "--alpha-max = fast" cam --timing "$timing" --alpha-max fast
expect_error "--max-pivot-distance = -1" cam --timing "$timing" --max-pivot-distance -1
expect_error "--gear-module = 2.2: must be an ISO 54 first-choice module" cam --timing "$timing" --gear-module 2.2
expect_error "cam.gear_module_mm = 0: must be an ISO 54" design --set cam.gear_module_mm=0
expect_error "--alpha = 60:50:1" sweep pressure --timing "$timing" --alpha 60:50:1
expect_error "--alpha = 50:60" sweep pressure --timing "$timing" --alpha 50:60

# An infeasible pressure-angle limit: exit 3, no output, the smallest feasible named.
rm -f "$dir/out.json" "$dir/cam.dxf"
"$synth" cam -q --timing "$timing" --alpha-max 45 -o "$dir/out.json" --dxf "$dir/cam.dxf" >"$dir/stdout" 2>"$dir/stderr"
rc=$?
if [ $rc -ne 3 ]; then echo "FAIL (infeasible cam): exit $rc, expected 3"; fail=$((fail+1));
elif ! grep -q "smallest feasible is 49" "$dir/stderr"; then echo "FAIL (infeasible cam): stderr:"; cat "$dir/stderr"; fail=$((fail+1));
elif [ -e "$dir/out.json" ] || [ -e "$dir/cam.dxf" ]; then echo "FAIL (infeasible cam): output written"; fail=$((fail+1));
else pass=$((pass+1)); fi
# A cam larger than the size bound: exit 3, the bound and the alpha_max that meets it named;
# that alpha_max then gives a cam within the bound, and 0.1 deg less does not (at the
# old pitch radius floor 1.1: at 2 this cam-free linkage has no cam within 0.5 m).
blunt=(--min-pitch-radius-ratio 1.1)
"$synth" cam -q "${blunt[@]}" --timing "$timing" --alpha-max 50 -o "$dir/out.json" >"$dir/stdout" 2>"$dir/stderr"
rc=$?
named=$(sed -n 's/.*exceeds the bound 0.5 m on the pivot distance; the smallest alpha_max within it is \([0-9.]*\) deg.*/\1/p' "$dir/stderr")
below=$(awk -v a="${named:-0}" 'BEGIN { printf "%.1f", a - 0.1 }')
if [ $rc -ne 3 ] || [ -z "$named" ] || [ -e "$dir/out.json" ]; then
  echo "FAIL (cam over the size bound): exit $rc"; cat "$dir/stderr"; fail=$((fail+1))
elif ! "$synth" cam -q "${blunt[@]}" --no-cross-check --timing "$timing" --alpha-max "$named" > /dev/null 2>&1 ||
     "$synth" cam -q "${blunt[@]}" --no-cross-check --timing "$timing" --alpha-max "$below" > /dev/null 2>&1; then
  echo "FAIL (cam over the size bound): $named deg is not the smallest alpha_max within 0.5 m"; fail=$((fail+1))
else pass=$((pass+1)); fi

# synth accel and synth sensors
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4\n10,2,0,30,3,1.5,4,2.5,45,2,1\n' > "$dir/nocol.csv"
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg\n10,2,0,30,3,1.5,4,2.5,45,2,1,135\n10,2,nan,30,3,1.5,4,2.5,45,2,1,135\n' > "$dir/nan.csv"
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg\n10,2,0,30,3,1.5,4,2.5,45,2,1\n' > "$dir/short.csv"
printf '{"crank": 35, "pedal": 15, "calf": 40, "thigh": 40, "rc1": [5, -5], "rc2": [-30, -5], "rt1": [-10, -5], "rt2": [-30, -5], "g": 980}' > "$dir/outside.json"
printf '{"crank": 35, "pedal": 15, "calf": 40, "thigh": 40, "rc1": [-10, -5], "rc2": [-10, -5], "rt1": [-10, -5], "rt2": [-30, -5], "g": 980}' > "$dir/zero.json"
printf '{"crank": 35, "pedal": 15, "calf": 40, "thigh": 40, "rc1": [-10, -5], "rc2": [-30, -5], "rt1": [-10, -5], "rt2": [-30, -5]}' > "$dir/nog.json"
expect_error "missing column theta04_deg" accel forward --input "$dir/nocol.csv"
expect_error "nan.csv:3 column alpha1" accel forward --input "$dir/nan.csv"
expect_error "short.csv:2" accel forward --input "$dir/short.csv"
expect_error "--input = $dir/missing.csv: cannot open" accel inverse --input "$dir/missing.csv"
expect_error "outside.json: rc1" accel forward --input "$dir/nan.csv" --params "$dir/outside.json"
expect_error "zero separation" accel forward --input "$dir/nan.csv" --params "$dir/zero.json"
expect_error "nog.json.g: missing" accel forward --input "$dir/nan.csv" --params "$dir/nog.json"
expect_error "missing column a_c1x" accel inverse --input "$dir/nocol.csv"
expect_error "--precision = 0" sensors --precision 0
expect_error "zero separation" sensors --separation 0:0.3:0.1
expect_error "rc2 = \[-0.6, -0.05\]: lies outside its segment" sensors --separation 0.5:0.5:0.1
expect_error "--preset" sensors --preset fast
expect_error "--hip = -0.15,0.60: the leg cannot follow" sensors --crank-length 0.2
expect_error "--calf-length = -1" sensors --calf-length -1

# synth kinematics on a simulated recording
"$synth" simulate-recording -q --seconds 2 -o "$dir/rec.csv" || { echo "FAIL: simulate-recording"; exit 1; }
python3 - "$dir" <<'PY'
import sys
d = sys.argv[1]
lines = open(d + "/rec.csv").read().splitlines()
open(d + "/gap.csv", "w").write("\n".join(lines[:50] + lines[54:]) + "\n")          # 4 samples lost
back = lines[:]; back[20] = lines[19]                                                 # repeated timestamp
open(d + "/back.csv", "w").write("\n".join(back) + "\n")
nan = lines[:]; cells = nan[30].split(","); cells[4] = "nan"; nan[30] = ",".join(cells)
open(d + "/recnan.csv", "w").write("\n".join(nan) + "\n")
for name, column in (("rechuge", 5), ("rectruth", 12)):                              # a reading, a truth
    huge = lines[:]; cells = huge[30].split(","); cells[column] = "1e308"; huge[30] = ",".join(cells)
    open(d + "/" + name + ".csv", "w").write("\n".join(huge) + "\n")
open(d + "/nocrank.csv", "w").write("\n".join(l.split(",", 2)[0] + "," + l.split(",", 2)[2] for l in lines) + "\n")
PY
expect_error "time_gap at sample 50 (line 51)" kinematics --recording "$dir/gap.csv"
expect_error "time does not increase" kinematics --recording "$dir/back.csv"
expect_error "recnan.csv:31 column a_c1y" kinematics --recording "$dir/recnan.csv"
expect_error "rechuge.csv: line 31 = 1e+308: an accelerometer reading beyond +-1000 g" kinematics --recording "$dir/rechuge.csv"
expect_error "rectruth.csv: line 31 column theta04_true_deg = 1e+308: must be within" kinematics --recording "$dir/rectruth.csv"
expect_error "missing column crank_counts (or crank_deg)" kinematics --recording "$dir/nocrank.csv"
expect_error "--window" kinematics --recording "$dir/rec.csv" --window 0
rm -f "$dir/out.csv"
if "$synth" kinematics -q --fill-gaps --recording "$dir/gap.csv" -o "$dir/out.csv" && [ "$(wc -l < "$dir/out.csv")" -eq "$(wc -l < "$dir/rec.csv")" ]; then
  pass=$((pass+1))
else
  echo "FAIL (--fill-gaps): not one row per sample of the original"; fail=$((fail+1))
fi

# synth design: an infeasible stage exits 3 and writes nothing (the stages
# one after the other: the best-path linkage lags 98 deg, so no cam at 45)
rm -rf "$dir/design"
"$synth" design -q --set linkage.starts=20 --set linkage.cam_aware=false --set cam.alpha_max_deg=45 -o "$dir/design" >"$dir/stdout" 2>"$dir/stderr"
rc=$?
if [ $rc -ne 3 ] || ! grep -q "stage cam: cw: the permissible region is empty" "$dir/stderr" || [ -e "$dir/design" ]; then
  echo "FAIL (design infeasible): exit $rc"; cat "$dir/stderr"; fail=$((fail+1))
else pass=$((pass+1)); fi
# A staging folder left by a killed run goes also when this run exits 3.
mkdir -p "$dir/stale/.synth-staging-2147483646"
"$synth" design -q --set linkage.starts=20 --set linkage.cam_aware=false --set cam.alpha_max_deg=45 -o "$dir/stale" > /dev/null 2>&1
rc=$?
if [ $rc -eq 3 ] && [ ! -e "$dir/stale/.synth-staging-2147483646" ]; then pass=$((pass+1))
else echo "FAIL (stale staging after an exit-3 run): exit $rc"; ls -a "$dir/stale"; fail=$((fail+1)); fi
expect_error "--set: cam.alpha: unknown option" design --set cam.alpha=45
# The cam-aware linkage needs what its proxy assumes of the later stages.
expect_error "cam.alpha_max_deg = null: must be given when linkage.cam_aware is true" design --set cam.alpha_max_deg=null
expect_error "timing.basis = polynomial: must be \"fourier\" when linkage.cam_aware is true" design --set timing.basis=polynomial
expect_error "timing.crank_angles = matched" design --set timing.crank_angles=matched
# The whole configuration is checked before the linkage search runs (each case exits at once).
expect_error "--set: cam.max_base_radius_m = -1: must be null or a length in (0, 10] m" design --set cam.max_base_radius_m=-1
expect_error "--set: cam.min_shaft_clearance_m = 1e+308: must be null or a length in \[0, 10\] m" design --set cam.min_shaft_clearance_m=1e308
expect_error "--set: timing.continuity = 7: must be 1, 2 or 3" design --set timing.continuity=7
expect_error "--set: timing.follower_degree = -2: must be a whole number >= 0" design --set timing.follower_degree=-2
expect_error "--set: cam.profile = flat: must be timing or refit" design --set cam.profile=flat
expect_error "timing.degree = 12: must be null or linkage.cam_harmonics (20)" design --set timing.degree=12 --set linkage.cam_harmonics=20
expect_error "cam.direction = sideways: must be cw, ccw or either" design --set cam.direction=sideways
# A design.json serves as the linkage file of synth timing and the timing file of synth cam.
if "$synth" design -q --set linkage.starts=20 -o "$dir/whole" > /dev/null &&
   "$synth" timing -q --linkage "$dir/whole/design.json" -o "$dir/t2.json" > /dev/null &&
   "$synth" cam -q --no-cross-check --timing "$dir/whole/design.json" -o "$dir/c2.json" > /dev/null; then
  pass=$((pass+1))
else
  echo "FAIL (stage commands on design.json)"; fail=$((fail+1))
fi
# All or nothing: when one file of a design cannot be written, none is left.
mkdir -p "$dir/blocked/report.html"
"$synth" design -q --set linkage.starts=20 -o "$dir/blocked" > /dev/null 2> "$dir/stderr"
rc=$?
if [ $rc -ne 2 ] || [ -e "$dir/blocked/design.json" ] || [ -e "$dir/blocked/cam.dxf" ] || ls -d "$dir"/blocked/.synth-staging-* > /dev/null 2>&1; then
  echo "FAIL (design all or nothing): exit $rc"; ls -la "$dir/blocked"; cat "$dir/stderr"; fail=$((fail+1))
else pass=$((pass+1)); fi
expect_error "--shard = 3/2" sweep heights --shard 3/2
expect_error "--jobs = 0" sweep heights --jobs 0
expect_error "within 0.5-2.5 m" sweep heights --from 2.4 --to 2.6 --step 0.1
expect_error "--thigh-ratio" sweep heights --thigh-ratio 0.3:0.2:0.01
expect_error "not valid JSON" design --config "$dir/truncated.json"


# Outputs. Only nodes made here, in the temporary folder: never a real device.
expect_error "^synth: -o = '': must not be empty" timing --linkage "$fixture" -o ''
expect_error "is an input of this command" timing --linkage "$timing" -o "$timing"
cp "$fixture" "$dir/copy.json"
before=$(md5sum < "$dir/copy.json")
"$synth" timing -q --linkage "$dir/copy.json" -o "$dir/copy.json" > /dev/null 2>&1
if [ $? -eq 2 ] && [ "$(md5sum < "$dir/copy.json")" = "$before" ]; then pass=$((pass+1)); else echo "FAIL (-o = input): input changed"; fail=$((fail+1)); fi
expect_error "^synth: --csv = $dir/c.json: is also the file of -o" cam --timing "$timing" --no-cross-check -o "$dir/c.json" --csv "$dir/c.json"
mkdir -p "$dir/isdir"
expect_error "^synth: -o = $dir/isdir: is a directory" timing --linkage "$fixture" -o "$dir/isdir"
written_into() {  # written_into NAME NODE: the node is written into and stays what it was
  local name=$1 node=$2 kind
  kind=$(stat -c %F "$node")
  if "$synth" timing -q --linkage "$fixture" -o "$node" > /dev/null 2>"$dir/stderr" && [ "$(stat -c %F "$node")" = "$kind" ] && ! compgen -G "$dir/.$(basename "$node").synth-*" > /dev/null; then
    pass=$((pass+1))
  else
    echo "FAIL (-o onto a $name): exit or node changed: $(stat -c %F "$node")"; cat "$dir/stderr"; fail=$((fail+1))
  fi
}
if mknod "$dir/nul" c 1 3 2>/dev/null; then written_into "character device" "$dir/nul"; else echo "skipped: mknod (not root)"; fi
mkfifo "$dir/fifo"
cat "$dir/fifo" > "$dir/fifo.out" &
reader=$!
written_into FIFO "$dir/fifo"
wait $reader
if grep -q '"follower"' "$dir/fifo.out"; then pass=$((pass+1)); else echo "FAIL (-o onto a FIFO): the reader got no document"; fail=$((fail+1)); fi
# A symbolic link is followed: its target gets the file, the link stays.
: > "$dir/target.json"; ln -s "$dir/target.json" "$dir/link.json"
if "$synth" timing -q --linkage "$fixture" -o "$dir/link.json" > /dev/null 2>&1 && [ -L "$dir/link.json" ] && [ -s "$dir/target.json" ]; then
  pass=$((pass+1)); else echo "FAIL (-o onto a symbolic link)"; fail=$((fail+1)); fi
# Several outputs: all or nothing, the error naming the option of the one that fails.
multi() {  # multi NEEDLE ARGS...: exit 2, NEEDLE on stderr, none of out.json, m.dxf, m.csv, m.html written
  local needle=$1; shift
  rm -f "$dir/out.json" "$dir/m.dxf" "$dir/m.csv" "$dir/m.html"
  "$synth" "$@" >/dev/null 2>"$dir/stderr"
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -q -- "$needle" "$dir/stderr" || ls "$dir"/out.json "$dir"/m.* "$dir"/.*.synth-* > /dev/null 2>&1; then
    echo "FAIL (all or nothing: $needle): exit $rc"; cat "$dir/stderr"; ls "$dir"; fail=$((fail+1))
  else pass=$((pass+1)); fi
}
multi "^synth: --dxf = $dir/no/c.dxf: the folder" cam -q --no-cross-check --timing "$timing" -o "$dir/out.json" --dxf "$dir/no/c.dxf"
multi "^synth: --csv = $dir/no/c.csv: the folder" cam -q --no-cross-check --timing "$timing" -o "$dir/out.json" --dxf "$dir/m.dxf" --csv "$dir/no/c.csv"
multi "^synth: --report = $dir/no/r.html: the folder" sweep pressure -q --timing "$timing" --alpha 60:60:1 -o "$dir/out.json" --csv "$dir/m.csv" --report "$dir/no/r.html"


# synth sweep merge: every row's types, the shard labels, before anything is written.
python3 - "$dir" <<'PY'
import copy, json, sys
d = sys.argv[1]
columns = ("sum_distance_m rms_distance_m crank_m b_over_a c_over_a d_over_a e_over_a gamma_deg transmission_min_deg "
           "transmission_max_deg timing_lag_range_deg timing_degree hip_F_deg2 knee_F_deg2 follower_amplitude_deg "
           "pivot_distance_m prime_radius_m base_radius_m alpha_max_deg max_pressure_angle_deg max_crank_error_deg "
           "phase_shift_percent shaft_clearance_m reach_margin_m tolerance_reach_margin_m machines_overreaching hip_window_m "
           "max_input_torque_nm max_input_power_w max_contact_stress_pa spring_preload_nm").split()
row = dict({c: 1.0 for c in columns}, height_m=1.75, thigh_m=0.42875, shank_m=0.4305, passed=True, crank_m=0.12)
def shard(k, n, rows):
    return {"input": {"config": {"linkage": {}}, "shard": f"{k}/{n}"}, "rows": rows}
def dump(name, doc):
    json.dump(doc, open(f"{d}/{name}.json", "w"))
r2 = dict(row, height_m=1.85, thigh_m=0.45325, shank_m=0.4551)
dump("sh1", shard(1, 2, [row])); dump("sh2", shard(2, 2, [r2]))
dump("sh2of3", shard(2, 3, [r2])); dump("sh1b", shard(1, 2, [r2]))
dump("strnum", shard(1, 2, [dict(row, crank_m="0.12")]))
dump("maybe", shard(1, 2, [dict(row, passed="maybe")]))
dump("strh", shard(1, 2, [dict(row, height_m="1.75")]))
dump("nopassed", shard(1, 2, [{k: v for k, v in row.items() if k != "passed"}]))
dump("rowsobj", {"input": {"shard": "1/2"}, "rows": {"a": 1}})
dump("nolabel", {"input": {"config": {}}, "rows": [row]})
dump("merged", {"input": {"config": {"linkage": {}}, "shard": "merged from 2 files"}, "rows": [row]})
fail = {"height_m": 1.75, "thigh_m": 0.42875, "shank_m": 0.4305, "passed": False, "failure": "stage cam: ..."}
dump("f1", shard(1, 2, [fail])); dump("f2", shard(2, 2, [dict(fail, height_m=1.85)]))
PY
expect_error "strnum.json: rows\[0\].crank_m = \"0.12\": must be a finite number" sweep merge "$dir/strnum.json" "$dir/sh2.json"
expect_error "maybe.json: rows\[0\].passed = \"maybe\": must be true or false" sweep merge "$dir/sh2.json" "$dir/maybe.json"
expect_error "strh.json: rows\[0\].height_m" sweep merge "$dir/strh.json" "$dir/sh2.json"
expect_error "nopassed.json: rows\[0\].passed: missing" sweep merge "$dir/nopassed.json" "$dir/sh2.json"
expect_error "rowsobj.json: rows = {\"a\":1}: must be an array" sweep merge "$dir/rowsobj.json"
expect_error "nolabel.json: input.shard: missing" sweep merge "$dir/nolabel.json"
expect_error "merged.json: input.shard = merged from 2 files" sweep merge "$dir/merged.json"
expect_error "shard 2/2 is missing" sweep merge "$dir/sh1.json"
expect_error "sh2of3.json: input.shard = 2/3: is of a run cut into 3 shards" sweep merge "$dir/sh1.json" "$dir/sh2of3.json"
expect_error "sh1b.json: input.shard = 1/2: is also the shard of $dir/sh1.json" sweep merge "$dir/sh1.json" "$dir/sh1b.json"
"$synth" sweep merge "$dir/sh2.json" "$dir/sh1.json" -o "$dir/merged-ok.json" > /dev/null 2>&1 && pass=$((pass+1)) || { echo "FAIL (merge of a complete set)"; fail=$((fail+1)); }
# Every design failed: the table is written, the exit status is 3.
rm -f "$dir/allfail.json"
"$synth" sweep merge "$dir/f1.json" "$dir/f2.json" -o "$dir/allfail.json" > /dev/null 2> "$dir/stderr"
rc=$?
if [ $rc -eq 3 ] && [ -s "$dir/allfail.json" ] && grep -q "none of the 2 designs passed" "$dir/stderr"; then pass=$((pass+1))
else echo "FAIL (sweep where every design fails): exit $rc"; cat "$dir/stderr"; fail=$((fail+1)); fi

# synth sweep patients: the file's columns, ids and values, named by file:line and column, before any design runs.
p="$dir/patients"
mkdir -p "$p"
printf 'id,height_m,thigh_m\nP1,1.7,0.4\n' > "$p/mixed.csv"
printf 'id,weight_kg\nP1,70\n' > "$p/unknown.csv"
printf 'height_m\n1.7\n' > "$p/noid.csv"
printf 'id\nP1\n' > "$p/novalue.csv"
printf 'id,thigh_m\nP1,0.4\n' > "$p/noshank.csv"
printf 'id,height_m\nP1,1.7\nP2,abc\n' > "$p/word.csv"
printf 'id,height_m\nP1,nan\n' > "$p/nan.csv"
printf 'id,height_m\nP1,3\n' > "$p/tall.csv"
printf 'id,thigh_m,shank_m\nP1,0.4,1.5\n' > "$p/shank.csv"
printf 'id,height_m\nP1,1.7\n\nP1,1.8\n' > "$p/dup.csv"
printf 'id,height_m\n,1.7\n' > "$p/noname.csv"
printf 'id,height_m\n"P1",1.7\n' > "$p/quoted.csv"
printf 'id,height_m\nP1,1.7,2\n' > "$p/cells.csv"
printf 'id,height_m\n' > "$p/empty.csv"
python3 -c 'print("id,height_m"); [print(f"P{i},1.7") for i in range(10001)]' > "$p/many.csv"
expect_error "^synth: $p/mixed.csv: header = thigh_m: mixes height_m with measured legs" sweep patients "$p/mixed.csv"
expect_error "^synth: $p/unknown.csv: header = weight_kg: unknown column" sweep patients "$p/unknown.csv"
expect_error "^synth: $p/noid.csv: header: missing column id" sweep patients "$p/noid.csv"
expect_error "^synth: $p/novalue.csv: header: missing column height_m" sweep patients "$p/novalue.csv"
expect_error "^synth: $p/noshank.csv: header: missing column shank_m" sweep patients "$p/noshank.csv"
expect_error "^synth: $p/word.csv:3 column height_m = abc: must be a finite number" sweep patients "$p/word.csv"
expect_error "^synth: $p/nan.csv:2 column height_m = nan: must be a finite number" sweep patients "$p/nan.csv"
expect_error "^synth: $p/tall.csv:2 column height_m = 3: must be between 0.5 and 2.5 m" sweep patients "$p/tall.csv"
expect_error "^synth: $p/shank.csv:2 column shank_m = 1.5: must be between 0.1 and 1.0 m" sweep patients "$p/shank.csv"
expect_error "^synth: $p/dup.csv:4 column id = P1: repeats the id of line 2" sweep patients "$p/dup.csv"
expect_error "^synth: $p/noname.csv:2 column id: must not be empty" sweep patients "$p/noname.csv"
expect_error "^synth: $p/quoted.csv:2 column id = \"P1\": must not hold quotes" sweep patients "$p/quoted.csv"
expect_error "^synth: $p/cells.csv:2 = 3 cells: expected 2" sweep patients "$p/cells.csv"
expect_error "^synth: $p/empty.csv: no data rows" sweep patients "$p/empty.csv"
expect_error "^synth: $p/many.csv:10002: more than 10000 patients" sweep patients "$p/many.csv"
expect_error "^synth: FILE = $p/missing.csv: cannot open file" sweep patients "$p/missing.csv"
expect_error "^synth: FILE is required" sweep patients
expect_error "^synth: --shard = 3/2" sweep patients "$p/dup.csv" --shard 3/2
# Merging patients shards: with heights shards, the same patient twice, a patient missing, another file's patients.
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
row = json.load(open(f"{d}/sh1.json"))["rows"][0]
people = [{"id": "A", "height_m": 1.75}, {"id": "B", "height_m": 1.85}]
def shard(k, n, rows, patients=people):
    return {"kind": "patients", "input": {"config": {"linkage": {}}, "patients": patients, "shard": f"{k}/{n}"}, "rows": rows}
def dump(name, doc):
    json.dump(doc, open(f"{d}/{name}.json", "w"))
a, b = dict(row, id="A"), dict(row, id="B", height_m=1.85)
dump("pa", shard(1, 2, [a])); dump("pb", shard(2, 2, [b]))
dump("pa2", shard(2, 2, [dict(a)])); dump("pnone", shard(2, 2, []))
dump("pother", shard(2, 2, [b], people[:1] + [{"id": "C", "height_m": 1.85}]))
dump("pnoid", shard(2, 2, [dict(row, id="")]))
dump("kindx", dict(shard(2, 2, [b]), kind="tradeoff"))
PY
expect_error "^synth: $dir/pa.json: kind = patients: the first shard is of sweep heights" sweep merge "$dir/sh1.json" "$dir/pa.json"
expect_error "^synth: $dir/sh2.json: kind = heights: the first shard is of sweep patients" sweep merge "$dir/pa.json" "$dir/sh2.json"
expect_error "^synth: FILES: patient A appears in two shards" sweep merge "$dir/pa.json" "$dir/pa2.json"
expect_error "^synth: FILES: patient B is in no shard" sweep merge "$dir/pa.json" "$dir/pnone.json"
expect_error "^synth: $dir/pother.json: input.patients: differs from the first shard's" sweep merge "$dir/pa.json" "$dir/pother.json"
expect_error "^synth: $dir/pnoid.json: rows\[0\].id = \"\": must be the patient's id" sweep merge "$dir/pa.json" "$dir/pnoid.json"
expect_error "^synth: $dir/kindx.json: kind = \"tradeoff\": must be \"patients\" or absent" sweep merge "$dir/pa.json" "$dir/kindx.json"
expect_error "^synth: FILES: shard 2/2 is missing" sweep merge "$dir/pa.json"
"$synth" sweep merge -q "$dir/pb.json" "$dir/pa.json" -o "$dir/pmerged.json" > /dev/null 2>&1 &&
  python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert [r["id"] for r in d["rows"]] == ["A", "B"] and d["kind"] == "patients"' "$dir/pmerged.json" &&
  pass=$((pass+1)) || { echo "FAIL (merge of a complete patients set, in the file's order)"; fail=$((fail+1)); }


# Numbers taken silently before: out of range, negative, fractional.
expect_error "^synth: --seed: must be a whole number in \[0, 18446744073709551615\], got '18446744073709551616'" linkage --seed 18446744073709551616
expect_error "^synth: --seed: must be a whole number" sensors --seed -1
expect_error "^synth: --seed: must be a whole number" simulate-recording --seed 18446744073709551616
printf '{"linkage": {"seed": 1e30}}' > "$dir/seed.json"
printf '{"linkage": {"starts": 20.5}}' > "$dir/starts.json"
expect_error "^synth: $dir/seed.json: linkage.seed = 1e+30: must be a whole number" design --config "$dir/seed.json"
expect_error "^synth: $dir/starts.json: linkage.starts = 20.5: must be a whole number" design --config "$dir/starts.json"
expect_error "^synth: --set: linkage.seed = -1: must be a whole number" design --set linkage.seed=-1
expect_error "^synth: --max-lag-range = -5: must be in \[1, 359\] deg (0: no limit)" linkage --max-lag-range -5
expect_error "^synth: --crank-speed = nan: must be a finite number" sensors --crank-speed nan
expect_error "^synth: --step = 1e-12: gives 7.6e+11 heights" sweep heights --step 1e-12
expect_error "^synth: --samples = 100000000: must be in \[36, 36000\]" cam --timing "$timing" --samples 100000000
expect_error "^synth: --samples = 100000000: must be in \[4, 36000\]" sensors --samples 100000000
expect_error "^synth: --seconds = 1e+06: --rate x --seconds" simulate-recording --rate 1000 --seconds 1e6
# Options without their mode.
expect_error "^synth: --joint-margin requires --optimize" sensors --joint-margin 0.01
expect_error "^synth: --points excludes --band-sd" linkage --points "$dir/four.csv" --band-sd 2
expect_error "^synth: --points excludes --knee-margin" linkage --points "$dir/four.csv" --knee-margin 2
# Messages that named the wrong option.
expect_error "^synth: --monte-carlo = -1" sensors --monte-carlo -1
expect_error "^synth: --seconds = 0" simulate-recording --seconds 0
expect_error "^synth: --thigh-length = 100: must be in \[0.001, 10\] m" sensors --thigh-length 100
expect_error "^synth: --thigh-length = 2: longer than --calf-length" sensors --thigh-length 2


# Nonsense accepted before.
python3 - "$fixture" "$timing" "$dir" <<'PY'
import json, sys
fixture, timing, d = sys.argv[1:4]
def edit(src, name, f):
    doc = json.load(open(src)); f(doc); json.dump(doc, open(f"{d}/{name}.json", "w"))
edit(fixture, "negcrank", lambda j: j["linkage"].update(crank_m=-j["linkage"]["crank_m"]))
edit(fixture, "negcoupler", lambda j: j["linkage"].update(coupler_m=-0.3))
edit(fixture, "infeasible", lambda j: j.update(feasible=False))
edit(fixture, "strtargets", lambda j: j.update(targets="many"))
edit(fixture, "strcrank", lambda j: j["linkage"].update(crank_m="0.12"))
edit(fixture, "gonegait", lambda j: j["input"].update(gait_file=d + "/gone.json"))
edit(timing, "tnegrocker", lambda j: j["source_linkage"]["linkage"].update(rocker_m=-0.3))
PY
expect_error "negcrank.json: linkage.crank_m = -0.1[0-9]*: must be a length > 0 m" timing --linkage "$dir/negcrank.json"
expect_error "negcoupler.json: linkage.coupler_m = -0.3: must be a length > 0 m" timing --linkage "$dir/negcoupler.json"
expect_error "tnegrocker.json: source_linkage: linkage.rocker_m = -0.3: must be a length > 0 m" cam --timing "$dir/tnegrocker.json"
expect_error "strtargets.json: targets = \"many\": must be an array" timing --linkage "$dir/strtargets.json"
expect_error "strcrank.json: linkage.crank_m = \"0.12\": must be a number" timing --linkage "$dir/strcrank.json"
expect_error "gonegait.json: input.gait_file = $dir/gone.json: cannot open" timing --linkage "$dir/gonegait.json"
# An infeasible linkage is timed, with a warning (also under -q).
"$synth" timing -q --linkage "$dir/infeasible.json" -o "$dir/t-inf.json" > /dev/null 2> "$dir/stderr"
if [ $? -eq 0 ] && grep -q "warning: .*records feasible: false" "$dir/stderr" && [ -s "$dir/t-inf.json" ]; then pass=$((pass+1))
else echo "FAIL (timing of an infeasible linkage: no warning)"; cat "$dir/stderr"; fail=$((fail+1)); fi
# accel: a reading whose result is not finite names the row and column; no file holds NaN or inf.
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg\n10,2,0,30,3,1.5,4,2.5,45,2,1,135\n10,1e300,0,30,3,1.5,4,2.5,45,2,1,135\n' > "$dir/huge.csv"
expect_error "huge.csv:3 column a_c1x = -\?inf: the result for this row is not finite" accel forward --input "$dir/huge.csv"
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg,omega1\n10,2,0,30,3,1.5,4,2.5,45,2,1,135,2\n' > "$dir/dupcol.csv"
expect_error "dupcol.csv:1 column 13 = omega1: repeats column 2" accel forward --input "$dir/dupcol.csv"
# A points file listing the path twice.
python3 -c "
import math
pts = [(0.3 * math.cos(2 * math.pi * i / 20), 0.1 * math.sin(2 * math.pi * i / 20)) for i in range(20)]
open('$dir/twice.csv', 'w').write(''.join(f'{x},{y}\n' for x, y in pts + pts))
open('$dir/closed.csv', 'w').write(''.join(f'{x},{y}\n' for x, y in pts + pts[:1]))"
expect_error "twice.csv:21 = 0.3,0: repeats the point of line 1" linkage --points "$dir/twice.csv"
# Timestamps in nanoseconds (or milliseconds) are not seconds.
python3 - "$dir" <<'PY'
import sys
d = sys.argv[1]
lines = open(d + "/rec.csv").read().splitlines()
out = [lines[0]]
for l in lines[1:]:
    c = l.split(","); c[0] = repr(float(c[0]) * 1e9); out.append(",".join(c))
open(d + "/ns.csv", "w").write("\n".join(out) + "\n")
PY
expect_error "ns.csv: time_s = [0-9.e+]* s median period: must be seconds" kinematics --recording "$dir/ns.csv"
# Friction: a UTF-8 byte-order mark and CRLF line ends are accepted; a CSV gait table needs no .csv name.
gait_csv=$(python3 - "$(dirname "$0")/../../data/normative_gait_young.json" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
rows = zip(g["hip_flexion_deg"]["mean"], g["hip_flexion_deg"]["sd"], g["knee_flexion_deg"]["mean"], g["knee_flexion_deg"]["sd"])
print("hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\\r\\n" + "".join(f"{a},{b},{c},{d}\\r\\n" for a, b, c, d in rows), end="")
PY
)
printf '\xef\xbb\xbf%b' "$gait_csv" > "$dir/bom.csv"
printf '%b' "$gait_csv" > "$dir/gait.txt"
printf '\xef\xbb\xbfx_m,y_m\r\n' > "$dir/bompts.csv"; tr -d '\r' < "$dir/closed.csv" | sed 's/$/\r/' >> "$dir/bompts.csv"
head -c 3 "$dir/bom.csv" | od -An -tx1 | grep -q "ef bb bf" || { echo "FAIL: fixture has no BOM"; fail=$((fail+1)); }
for g in bom.csv gait.txt; do
  if "$synth" linkage -q --starts 3 --refine 1 --gait "$dir/$g" -o "$dir/lg.json" > /dev/null 2> "$dir/stderr" || [ $? -eq 3 ]; then pass=$((pass+1))
  else echo "FAIL (gait table $g refused)"; cat "$dir/stderr"; fail=$((fail+1)); fi
done
if "$synth" linkage -q --starts 3 --refine 1 --points "$dir/bompts.csv" -o "$dir/lp.json" > /dev/null 2> "$dir/stderr" || [ $? -eq 3 ]; then pass=$((pass+1))
else echo "FAIL (points with BOM and CRLF refused)"; cat "$dir/stderr"; fail=$((fail+1)); fi
{ printf '\xef\xbb\xbf'; sed 's/$/\r/' "$dir/rec.csv"; } > "$dir/bomrec.csv"
if "$synth" kinematics -q --recording "$dir/bomrec.csv" -o "$dir/k.csv" > /dev/null 2> "$dir/stderr"; then pass=$((pass+1))
else echo "FAIL (recording with BOM and CRLF refused)"; cat "$dir/stderr"; fail=$((fail+1)); fi

expect_error "^synth: command = frobnicate: unknown: expected one of linkage" frobnicate
expect_error "^synth: sweep subcommand = nothing: unknown: expected one of heights, patients, merge, pressure" sweep nothing
expect_error "^synth: accel subcommand = sideways: unknown" accel sideways

# A stage's bad value is named by where it came from (the file and key, --set and key, or the flag).
printf '{"cam": {"samples": 3}}' > "$dir/samples.json"
expect_error "^synth: $dir/samples.json: cam.samples = 3: must be in \[36, 36000\]" design --config "$dir/samples.json"
expect_error "^synth: --set: cam.alpha_max_deg = 95: must be in \[0.1, 85\] deg" design --set linkage.cam_aware=false --set cam.alpha_max_deg=95
expect_error "^synth: --set: cam.follower_length_m = -1: must be in \[0.001, 10\] m" design --set linkage.cam_aware=false --set cam.follower_length_m=-1
expect_error "^synth: --set: timing.continuity = 7: must be 1, 2 or 3" design --set timing.continuity=7
expect_error "^synth: --set: linkage.height_m = 3: must be between 0.5 and 2.5 m" design --set linkage.height_m=3
expect_error "^synth: --height = 3: must be between 0.5 and 2.5 m" design --height 3
expect_error "^synth: --set: cam.alpha_max_deg = 95: must be in \[0.1, 85\] deg" design --set cam.alpha_max_deg=95
expect_error "^synth: --set: linkage.starts = 0" sweep heights --from 1.75 --to 1.75 --set linkage.starts=0

# synth tradeoff: the grid and the shards, refused by option before any design runs.
expect_error "^synth: --alpha = 90: must be in \[0.1, 85\] deg" tradeoff --alpha 35,90
expect_error "^synth: --alpha = 35,,40: expected degrees" tradeoff --alpha 35,,40
expect_error "^synth: --alpha = 40,: expected degrees" tradeoff --alpha 40,
expect_error "^synth: --alpha = nan: expected degrees" tradeoff --alpha nan
expect_error "^synth: --size-bounds = 0.3/0.4: a base radius bound must be in (0, the pivot bound 0.3) m" tradeoff --size-bounds 0.3/0.4
expect_error "^synth: --size-bounds = 0.3/0.1/0.2: expected PIVOT\[/BASE\]" tradeoff --size-bounds 0.3/0.1/0.2
expect_error "^synth: --size-bounds = -1: a pivot distance bound must be in (0, 10\] m" tradeoff --size-bounds -1
expect_error "^synth: --shard = 0/2: expected K/N" tradeoff --shard 0/2
expect_error "^synth: --jobs = 0: must be in \[1, 1024\]" tradeoff --jobs 0
expect_error "^synth: --report = $dir/r.html: needs the whole grid" tradeoff --shard 1/2 --report "$dir/r.html"
expect_error "^synth: --alpha = 1:2: expected degrees" tradeoff --alpha 1:2
expect_error "^synth: --alpha = 1,2,3,[0-9,]*\.\.\. (230 bytes): with --size-bounds gives 1040 designs: at most 1000" tradeoff --alpha "$(seq -s, 1 1 80)" \
  --size-bounds 0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1,1.1,1.2,1.3
expect_error "^synth: --set: cam.direction = sideways: must be cw, ccw or either" tradeoff --alpha 50 --size-bounds 0.5 --set cam.direction=sideways
expect_error "^synth: --alpha: is an option of synth tradeoff, not of tradeoff merge" tradeoff --alpha 50 merge "$dir/sh1.json"
expect_error "^synth: tradeoff subcommand = mrege: unknown: expected one of merge" tradeoff mrege
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
cell = {"alpha_max_deg": 50.0, "max_pivot_distance_m": 0.5, "max_base_radius_m": 0.15, "passed": True, "sum_distance_m": 0.05,
        "max_pressure_angle_deg": 49.9, "pivot_distance_m": 0.3, "base_radius_m": 0.1, "cam_direction": "ccw"}
def doc(k, n, cells, **input):
    i = dict({"alpha_deg": [50.0], "size_bounds": [[0.5, 0.15], [0.6, 0.2]], "config": {"linkage": {}, "cam": {}}, "shard": f"{k}/{n}"}, **input)
    return {"kind": "tradeoff", "input": i, "cells": cells}
def dump(name, d_):
    json.dump(d_, open(f"{d}/{name}.json", "w"))
c2 = dict(cell, max_pivot_distance_m=0.6, max_base_radius_m=0.2, sum_distance_m=0.06)
dump("t1", doc(1, 2, [cell])); dump("t2", doc(2, 2, [c2]))
dump("tstr", doc(2, 2, [dict(c2, sum_distance_m="0.05")]))
dump("tdir", doc(2, 2, [dict(c2, cam_direction="up")]))
dump("tnan", doc(2, 2, [dict(c2, crank_m=None, gamma_deg="x")]))
dump("tother", doc(2, 2, [c2], alpha_deg=[45.0]))
dump("tdup", doc(2, 2, [cell]))
dump("tgrid", doc(2, 2, [c2], size_bounds="0.5"))
dump("tconfig", doc(2, 2, [c2], config={"cam": {}}))
PY
expect_error "sh1.json: kind = null: must be \"tradeoff\"" tradeoff merge "$dir/sh1.json"
expect_error "tstr.json: cells\[0\].sum_distance_m = \"0.05\": must be a finite number" tradeoff merge "$dir/t1.json" "$dir/tstr.json"
expect_error "tdir.json: cells\[0\].cam_direction = \"up\": must be \"cw\" or \"ccw\"" tradeoff merge "$dir/t1.json" "$dir/tdir.json"
expect_error "tnan.json: cells\[0\].gamma_deg = \"x\": must be a finite number" tradeoff merge "$dir/t1.json" "$dir/tnan.json"
expect_error "tother.json: input: differs from the first shard's" tradeoff merge "$dir/t1.json" "$dir/tother.json"
expect_error "the cell alpha_max 50 deg, pivot <= 0.5 m is in two shards" tradeoff merge "$dir/t1.json" "$dir/tdup.json"
expect_error "tgrid.json: input.size_bounds: must be an array" tradeoff merge "$dir/tgrid.json"
expect_error "tconfig.json: input.config.linkage: missing" tradeoff merge "$dir/tconfig.json"
expect_error "shard 2/2 is missing" tradeoff merge "$dir/t1.json"
if "$synth" tradeoff merge "$dir/t2.json" "$dir/t1.json" -o "$dir/tm.json" > "$dir/stdout" 2> "$dir/stderr" &&
   python3 -c "import json,sys; d=json.load(open(sys.argv[1])); f=d['front']; assert [r['carried'] for r in f]==[False,True] and f[1]['designed_max_pivot_distance_m']==0.5 and d['references']==[], f" "$dir/tm.json"; then
  pass=$((pass+1))
else echo "FAIL (tradeoff merge of a complete set)"; cat "$dir/stderr"; fail=$((fail+1)); fi

# A sweep in which every design fails: its table is written, exit 3.
rm -f "$dir/failsweep.json"
"$synth" sweep heights -q --from 1.75 --to 1.75 --set linkage.starts=5 --set linkage.refine=1 --set cam.alpha_max_deg=45 \
  -o "$dir/failsweep.json" > /dev/null 2> "$dir/stderr"
rc=$?
if [ $rc -eq 3 ] && [ -s "$dir/failsweep.json" ] && grep -q "none of the 1 designs passed" "$dir/stderr"; then pass=$((pass+1))
else echo "FAIL (sweep heights where every design fails): exit $rc"; cat "$dir/stderr"; fail=$((fail+1)); fi

# synth adjustable and synth family: the range and the adjustments, refused before any design runs.
expect_error "^synth: --from = 1.8: must not be above --to (1.7)" adjustable --from 1.8 --to 1.7
expect_error "^synth: --step = 0: must be in (0, 1\] m" adjustable --from 1.7 --to 1.8 --step 0
expect_error "^synth: --step = -0.01: must be in (0, 1\] m" adjustable --from 1.7 --to 1.8 --step -0.01
expect_error "^synth: --adjust = hip,knee: unknown adjustment 'knee'" adjustable --from 1.7 --to 1.8 --adjust hip,knee
expect_error "^synth: --adjust = hip,hip: names 'hip' twice" adjustable --from 1.7 --to 1.8 --adjust hip,hip
expect_error "^synth: --nominal = 1.9: must be in \[1.7, 1.8\] m (within the range)" adjustable --from 1.7 --to 1.8 --nominal 1.9
expect_error "^synth: --set: linkage.height_m: the heights come from --from and --to" adjustable --from 1.7 --to 1.8 --set linkage.height_m=1.7
expect_error "--to" adjustable --from 1.7
expect_error "^synth: --from = 2.2: must not be above --to (2.13)" family --from 2.2
expect_error "^synth: --adjust = crank,: none, or a comma list" family --adjust crank,
expect_error "^synth: --to = 3: must be in \[0.5, 2.5\] m" family --to 3
# Their --report pages: refused before any design runs, and then neither file is written.
multi "^synth: --report = $dir/no/r.html: the folder" adjustable -q --from 1.7 --to 1.8 -o "$dir/out.json" --report "$dir/no/r.html"
multi "^synth: --report = $dir/no/r.html: the folder" family -q -o "$dir/out.json" --report "$dir/no/r.html"
expect_error "^synth: --report = '': must not be empty" adjustable --from 1.7 --to 1.8 --report ''
mkdir -p "$dir/a-folder"
expect_error "^synth: --report = $dir/a-folder: " family --report "$dir/a-folder"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
