#!/usr/bin/env bash
# A short run of every command, for the sanitized build (the long CLI tests
# run once, in Release): each command on small inputs exits 0 and writes its
# outputs, and one bad input of each family exits 2 with nothing written.
# The sanitizers fail the run on any report (abort_on_error).
set -u
synth=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
cat > "$dir/cheap.json" <<'JSON'
{"linkage": {"starts": 20, "refine": 1, "cam_aware": false}, "timing": {"degree": 24},
 "cam": {"alpha_max_deg": 60, "max_pivot_distance_m": 0.6, "max_base_radius_m": null, "samples": 720,
         "cross_check": false, "min_pitch_radius_ratio": 1.1}}
JSON
ok() {  # ok OUTPUT COMMAND ARGS...: exit 0 and OUTPUT written (- for none)
  local want=$1; shift
  if "$synth" "$@" > "$dir/stdout" 2> "$dir/stderr" && { [ "$want" = - ] || [ -s "$dir/$want" ]; }; then
    pass=$((pass + 1))
  else
    echo "FAIL (synth $*): exit $?, $want"; sed 's/^/  /' "$dir/stderr" | tail -n 5; fail=$((fail + 1))
  fi
}
refused() {  # refused OUTPUT COMMAND ARGS...: exit 2 and OUTPUT not written
  local out=$1; shift
  "$synth" "$@" > /dev/null 2> "$dir/stderr"
  local got=$?
  if [ $got -eq 2 ] && [ ! -e "$dir/$out" ]; then pass=$((pass + 1)); else echo "FAIL (synth $*): exit $got, not 2"; fail=$((fail + 1)); fi
}
cd "$dir"
ok design/design.json design -q --height 1.75 --config cheap.json -o design
ok dynamics.csv dynamics --design design/design.json --set dynamics.friction=0.05 -o dynamics.json --csv dynamics.csv
ok linkage.json linkage -q --height 1.75 --starts 20 --refine 1 -o linkage.json
ok timing.json timing -q --linkage "$here/../data/linkage-H1.75.json" -o timing.json
ok cam.dxf cam -q --timing timing.json --alpha-max 60 --min-pitch-radius-ratio 1.1 --no-cross-check -o cam.json --dxf cam.dxf --csv cam.csv
ok pressure.json sweep pressure -q --timing timing.json --alpha 55:60:5 --direction cw -o pressure.json
ok sweep.json sweep heights -q --from 1.6 --to 1.9 --step 0.3 --config cheap.json -o sweep.json --report sweep.html
printf 'id,height_m\nP1,1.70\n' > patients.csv
ok s1.json sweep patients -q patients.csv --config cheap.json --shard 1/1 -o s1.json
ok merged.json sweep merge -q s1.json -o merged.json --csv merged.csv
ok tradeoff.json tradeoff -q --height 1.75 --alpha 60 --size-bounds 0.6/0.3 --config cheap.json -o tradeoff.json --report tradeoff.html
ok adjustable.json adjustable -q --from 1.74 --to 1.75 --adjust hip --config cheap.json -o adjustable.json --report adjustable.html
ok family.json family -q --from 1.74 --to 1.75 --config cheap.json -o family.json
ok sensors.json sensors -q --precision 5 --separation 0.1:0.1:0.1 --monte-carlo 50 -o sensors.json
ok rec.csv simulate-recording --seconds 0.5 -o rec.csv
ok kin.csv kinematics --recording rec.csv -o kin.csv
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg\n30,6,0,-20,1,0,1.5,0,-60,1,0,20\n' > state.csv
ok readings.csv accel forward --input state.csv --preset thesis -o readings.csv
ok inverse.csv accel inverse --input readings.csv --preset thesis -o inverse.csv
refused bad design -q --height 1.75 --set linkage.starts=20.5 -o bad
refused bad.json timing -q --linkage patients.csv -o bad.json
refused bad.json cam -q --timing timing.json --alpha-max nan -o bad.json
refused bad.json sensors -q --samples 2 -o bad.json
refused bad.json dynamics --design design/design.json --set dynamics.cycle_time_s=0 -o bad.json
echo "cli_smoke: $pass passed, $fail failed"
exit $((fail > 0))
