#!/usr/bin/env bash
# The outputs a change of structure must leave byte-identical, written by one
# binary into one folder:
#   bash scripts/output_snapshot.sh BIN DIR
# Run it with the build before and after the change and compare the folders
# (diff -r OLD NEW). It runs: the default design, a measured leg, a floor
# pivot region and a failing design, a bad input; the stage commands on the
# shipped linkage fixture; a pressure sweep, a height sweep, a patients
# sweep, two trade-off grids, the sensors study and placement, a simulated
# recording and its kinematics; and every command's --help. The exit status,
# stdout and stderr of each are kept beside its files. About 5 min.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"; mkdir -p "$out"; cd "$out" || exit 2
# Inputs are copied in, so that no document records where the checkout is.
cp "$src/tests/data/linkage-H1.75.json" linkage-in.json
cp "$src/data/design-sequential.json" seq.json
printf 'id,height_m\nP1,1.62\nP2,1.91\n' > patients.csv
run() {  # run NAME ARGS...: NAME.rc, NAME.stdout, NAME.stderr
  local name=$1; shift
  echo "output_snapshot: $name" >&2
  "$bin" "$@" > "$name.stdout" 2> "$name.stderr"
  echo $? > "$name.rc"
}
run design_default design --height 1.75 -o design_default --json
run design_leg design --thigh 0.43 --shank 0.43 -o design_leg --json
run design_floor design --height 1.75 --set linkage.pivot_region=floor -o design_floor --json
run design_fail design --height 1.75 --set cam.max_base_radius_m=0.01 -o design_fail --json
run design_bad design --height 1.75 --set linkage.starts=20.5 -o design_bad
run linkage linkage --height 1.75 -o linkage.json --json
run timing timing --linkage linkage-in.json -o timing.json --json
run cam cam --timing timing.json -o cam.json --dxf cam.dxf --csv cam.csv --json
run pressure sweep pressure --timing timing.json --alpha 40:60:5 -o pressure.json
run sweep sweep heights --from 1.6 --to 1.9 --step 0.15 --config seq.json --set linkage.starts=20 --set linkage.refine=1 \
  -o sweep.json --csv sweep.csv --report sweep.html -q
run patients sweep patients patients.csv --config seq.json --set linkage.starts=20 -q -o patients.json \
  --csv patients-table.csv --report patients.html
run tradeoff tradeoff --height 1.75 --alpha 55,60 --size-bounds 0.5 --config seq.json --set linkage.starts=20 \
  --set linkage.refine=1 -o tradeoff.json --csv tradeoff.csv -q
run tradeoff_pass tradeoff --height 1.75 --alpha 45,50 --size-bounds 0.26/0.075,0.5 --set linkage.starts=30 \
  --set linkage.refine=2 -q -o tradeoff_pass.json --csv tradeoff_pass.csv --report tradeoff_pass.html
run sensors sensors --optimize -o sensors.json
run sensors_both sensors --precision 3,5 --segment both --json
run simrec simulate-recording --seconds 2 -o rec.csv
run kinematics kinematics --recording rec.csv -o kin.csv
for c in design linkage timing cam sweep tradeoff adjustable family accel sensors simulate-recording kinematics; do
  run "help_$c" "$c" --help
done
# Help names the binary by the path it was called with.
sed -i "s#$bin#synth#g" help_*.stdout
