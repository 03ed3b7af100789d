#!/usr/bin/env bash
# The second round of hostile input, by class, on every command it reaches:
# - every JSON reader given a value nested 100 000 deep, and a key given
#   twice: exit 2, one short line naming the file, no crash;
# - every command's stdout mode onto a full device and onto a closed
#   stdout: a non-zero exit and "stdout: write failed", never exit 0 (a
#   command's summary on stdout is output too: with -o, a closed stdout
#   still fails it; only a command that prints nothing passes);
# - every output option through a prepared FILE.tmp link (its target is
#   untouched), a dangling link (its target is created) and a FIFO (a
#   reader gets the file);
# - every path option, positional file and --set given bytes that are not
#   UTF-8: exit 2, one line naming the option, the bytes shown as \xHH.
# Devices are made in the test's own folder, never the system's.
set -u
synth=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
fail=0; pass=0
linkage="$here/../data/linkage-H1.75.json"
cat > cheap.json <<'JSON'
{"linkage": {"starts": 20, "refine": 1, "cam_aware": false}, "timing": {"degree": 24},
 "cam": {"alpha_max_deg": 60, "max_pivot_distance_m": 0.6, "max_base_radius_m": null, "samples": 720,
         "cross_check": false, "min_pitch_radius_ratio": 1.1}}
JSON
fixture() { "$synth" "$@" > /dev/null 2> fixture.err || { echo "FAIL: fixture synth $*"; cat fixture.err; exit 1; }; }
fixture timing -q --linkage "$linkage" -o timing.json
fixture design -q --height 1.75 --config cheap.json -o design
fixture sweep heights -q --from 1.75 --to 1.75 --step 0.1 --config cheap.json -o shard.json
fixture tradeoff -q --height 1.75 --alpha 60 --size-bounds 0.6/0.3 --config cheap.json -o cell.json
fixture simulate-recording -q --seconds 0.5 -o rec.csv
printf 'id,height_m\nP1,1.75\n' > patients.csv
printf 'theta1_deg,omega1,alpha1,theta2_deg,omega2,alpha2,omega3,alpha3,theta03_deg,omega4,alpha4,theta04_deg\n30,6,0,-20,1,0,1.5,0,-60,1,0,20\n' > state.csv
fixture accel forward --input state.csv --preset thesis -o readings.csv
if ! mknod full c 1 7 2> /dev/null; then echo "skipped: mknod (not root): no full device"; fi

one_line_exit2() {  # one_line_exit2 CASE NEEDLE: the last run exited 2 with one line holding NEEDLE
  local name=$1 needle=$2
  if [ "$rc" -ne 2 ]; then echo "FAIL ($name): exit $rc, expected 2"; head -c 300 stderr; echo; fail=$((fail+1)); return; fi
  if [ "$(wc -l < stderr)" -ne 1 ] || [ "$(wc -c < stderr)" -gt 1000 ]; then
    echo "FAIL ($name): not one short line ($(wc -c < stderr) bytes)"; head -c 300 stderr; echo; fail=$((fail+1)); return
  fi
  if ! grep -qF -- "$needle" stderr; then echo "FAIL ($name): stderr lacks '$needle':"; cat stderr; fail=$((fail+1)); return; fi
  pass=$((pass+1))
}

# 1. Every JSON reader: 100 000 levels, and a repeated key.
python3 -c "
n = 100000
open('deep.json', 'w').write('{\"linkage\": {\"starts\": ' + '[' * n + ']' * n + '}}')
open('twice.json', 'w').write('{\"linkage\": {\"starts\": 10}, \"linkage\": {\"refine\": 3}}')
"
json_reader() {  # json_reader OPTION COMMAND ARGS... (the document's place is F)
  local option=$1; shift
  local doc args a
  for doc in deep twice; do
    args=()
    for a in "$@"; do args+=("${a/#F/$doc.json}"); done
    "$synth" "${args[@]}" > stdout 2> stderr
    rc=$?
    if [ $doc = deep ]; then one_line_exit2 "$* ($doc)" "$doc.json: not valid JSON: nested deeper than 64 levels"
    else one_line_exit2 "$* ($doc)" "$doc.json: not valid JSON: the key \"linkage\" is given twice in one object"; fi
  done
}
json_reader --config design --config F --print-config
json_reader --config design -q --config F -o out
json_reader --config sweep heights -q --config F --from 1.75 --to 1.75 --step 0.1
json_reader --config sweep patients -q --config F patients.csv
json_reader --config tradeoff -q --config F --alpha 60
json_reader --config adjustable -q --config F --from 1.74 --to 1.75
json_reader --config family -q --config F --from 1.74 --to 1.75
json_reader --family sweep patients -q --family F patients.csv
json_reader --gait linkage -q --gait F
json_reader --gait design -q --gait F -o out
json_reader --linkage timing -q --linkage F
json_reader --timing cam -q --timing F
json_reader --timing sweep pressure -q --timing F
json_reader --design dynamics --design F
json_reader FILES sweep merge -q F
json_reader FILES tradeoff merge -q F
json_reader --params kinematics --recording rec.csv --params F
json_reader --params accel forward --input state.csv --params F
json_reader --params accel inverse --input readings.csv --params F

# 2. Every stdout mode onto a full device and a closed stdout.
stdout_lost() {  # stdout_lost COMMAND ARGS...
  local how
  for how in full closed; do
    if [ $how = full ]; then
      [ -c full ] || continue
      "$synth" "$@" > full 2> stderr
    else
      "$synth" "$@" >&- 2> stderr
    fi
    rc=$?
    if [ $rc -eq 0 ] || ! grep -q "synth: stdout: write failed" stderr; then
      echo "FAIL (synth $* > $how): exit $rc"; head -c 300 stderr; echo; fail=$((fail+1))
    else pass=$((pass+1)); fi
  done
}
stdout_lost design --print-config
stdout_lost design -q --height 1.75 --config cheap.json -o jd --json
stdout_lost linkage -q --height 1.75 --starts 20 --refine 1 --json
stdout_lost timing -q --linkage "$linkage" --json
stdout_lost cam -q --timing timing.json --alpha-max 60 --min-pitch-radius-ratio 1.1 --no-cross-check --samples 720 --json
stdout_lost sweep pressure -q --timing timing.json --alpha 60:60:1 --direction cw --samples 720 --json
stdout_lost sweep heights -q --from 1.75 --to 1.75 --step 0.1 --config cheap.json --json
stdout_lost sweep patients -q patients.csv --config cheap.json --json
stdout_lost sweep merge -q shard.json --json
stdout_lost tradeoff -q --height 1.75 --alpha 60 --size-bounds 0.6/0.3 --config cheap.json --json
stdout_lost tradeoff merge -q cell.json --json
stdout_lost adjustable -q --from 1.74 --to 1.75 --config cheap.json --json
stdout_lost family -q --from 1.74 --to 1.75 --config cheap.json --json
stdout_lost dynamics --design design/design.json --json
stdout_lost sensors -q --precision 5 --separation 0.1:0.1:0.1 --monte-carlo 0 --json
stdout_lost simulate-recording -q --seconds 0.5
stdout_lost kinematics -q --recording rec.csv --json
stdout_lost accel forward --input state.csv --preset thesis
stdout_lost accel inverse --input readings.csv --preset thesis
# A command that writes nothing to stdout is not failed by a closed one.
if "$synth" simulate-recording -q --seconds 0.5 -o closed.csv >&- 2> stderr && [ -s closed.csv ]; then pass=$((pass+1)); else
  echo "FAIL (closed stdout, output to -o): exit $?"; cat stderr; fail=$((fail+1)); fi

# 3. Every output option through a prepared temporary link, a dangling link, a FIFO.
through_links() {  # through_links OPTION COMMAND ARGS...: OPTION's file is given last
  local option=$1; shift
  rm -rf links && mkdir links
  echo victim > links/victim.txt
  ln -s victim.txt links/out.tmp
  ln -s victim.txt links/.out.tmp
  if "$synth" "$@" "$option" links/out > /dev/null 2> stderr && [ "$(cat links/victim.txt)" = victim ] &&
     [ -f links/out ] && [ ! -L links/out ] && [ -s links/out ] && [ -z "$(find links -name '.*.synth-*')" ]; then
    pass=$((pass+1)); else echo "FAIL ($* $option through a prepared FILE.tmp link)"; cat stderr; ls -la links; fail=$((fail+1)); fi
  ln -s made links/dangling
  if "$synth" "$@" "$option" links/dangling > /dev/null 2> stderr && [ -L links/dangling ] && [ -s links/made ]; then
    pass=$((pass+1)); else echo "FAIL ($* $option onto a dangling link)"; cat stderr; ls -la links; fail=$((fail+1)); fi
  mkfifo links/fifo
  cat links/fifo > links/fifo.out &
  local reader=$!
  if "$synth" "$@" "$option" links/fifo > /dev/null 2> stderr && wait $reader && [ -s links/fifo.out ] && [ -p links/fifo ]; then
    pass=$((pass+1)); else echo "FAIL ($* $option onto a FIFO)"; cat stderr; fail=$((fail+1)); kill $reader 2> /dev/null; fi
}
through_links -o timing -q --linkage "$linkage"
through_links -o linkage -q --height 1.75 --starts 20 --refine 1
for o in -o --dxf --csv; do through_links $o cam -q --timing timing.json --alpha-max 60 --min-pitch-radius-ratio 1.1 --no-cross-check --samples 720; done
for o in -o --csv --report; do through_links $o sweep pressure -q --timing timing.json --alpha 60:60:1 --direction cw --samples 720; done
for o in -o --csv --report; do through_links $o sweep merge -q shard.json; done
for o in -o --csv --report; do through_links $o tradeoff merge -q cell.json; done
for o in -o --csv; do through_links $o dynamics --design design/design.json; done
through_links -o sensors -q --precision 5 --separation 0.1:0.1:0.1 --monte-carlo 0
through_links -o simulate-recording -q --seconds 0.5
through_links -o kinematics -q --recording rec.csv
through_links -o accel forward --input state.csv --preset thesis
through_links -o accel inverse --input readings.csv --preset thesis

# 4. Bytes that are not UTF-8 in every path option, positional file and --set.
bad=$'M\xfcller'
not_utf8() {  # not_utf8 OPTION COMMAND ARGS... (V in an argument stands for the bytes)
  local option=$1; shift
  local args=() a
  for a in "$@"; do args+=("${a//V/$bad}"); done
  "$synth" "${args[@]}" > stdout 2> stderr
  rc=$?
  one_line_exit2 "$* with Latin-1 bytes" "M\\xFCller"
  grep -qF -- "$option" stderr || { echo "FAIL ($*): does not name $option"; cat stderr; fail=$((fail+1)); }
}
not_utf8 --gait linkage -q --gait V
not_utf8 --points linkage -q --points V
not_utf8 -o linkage -q -o V
not_utf8 --linkage timing -q --linkage V
not_utf8 --gait timing -q --linkage "$linkage" --gait V
not_utf8 -o timing -q --linkage "$linkage" -o V
not_utf8 --timing cam -q --timing V
for o in --dxf --csv -o; do not_utf8 $o cam -q --timing timing.json $o V; done
not_utf8 --timing sweep pressure -q --timing V
for o in --csv --report -o; do not_utf8 $o sweep pressure -q --timing timing.json $o V; done
for c in "sweep heights" tradeoff "adjustable --from 1.74 --to 1.75" "family --from 1.74 --to 1.75"; do
  # shellcheck disable=SC2086
  not_utf8 --config $c -q --config V
  # shellcheck disable=SC2086
  not_utf8 --set $c -q --set "V"
  # shellcheck disable=SC2086
  not_utf8 -o $c -q -o V
done
for o in --csv --report; do not_utf8 $o sweep heights -q $o V; not_utf8 $o tradeoff -q $o V; done
not_utf8 --report adjustable --from 1.74 --to 1.75 -q --report V
not_utf8 --report family --from 1.74 --to 1.75 -q --report V
not_utf8 FILE sweep patients -q V
not_utf8 --family sweep patients -q --family V patients.csv
not_utf8 --set sweep patients -q --set V patients.csv
not_utf8 FILES sweep merge -q V
not_utf8 FILES tradeoff merge -q V
for o in -o --csv --report; do not_utf8 $o sweep merge -q shard.json $o V; not_utf8 $o tradeoff merge -q cell.json $o V; done
not_utf8 --config design --config V --print-config
not_utf8 --gait design -q --gait V -o out
not_utf8 --set design --set "linkage.gait_file=V" --print-config
not_utf8 --set design --set "V=1" --print-config
not_utf8 -o design -q -o V
not_utf8 --design dynamics --design V
not_utf8 --set dynamics --design design/design.json --set "dynamics.V=1"
for o in -o --csv; do not_utf8 $o dynamics --design design/design.json $o V; done
not_utf8 -o sensors -q -o V
not_utf8 -o simulate-recording -q -o V
not_utf8 --recording kinematics -q --recording V
not_utf8 --params kinematics -q --recording rec.csv --params V
not_utf8 -o kinematics -q --recording rec.csv -o V
for c in forward inverse; do
  not_utf8 --input accel $c --input V
  not_utf8 --params accel $c --input state.csv --params V
  not_utf8 -o accel $c --input state.csv -o V
done

# 5. The first findings' other classes, each refused before any design runs.
refused() {  # refused NEEDLE COMMAND ARGS...: exit 2, one line with NEEDLE, within 5 s
  local needle=$1; shift
  timeout 5 "$synth" "$@" > stdout 2> stderr
  rc=$?
  one_line_exit2 "$*" "$needle"
}
refused "--jobs = 100000: must be in [1, 1024]" sweep heights -q --from 1.75 --to 1.75 --step 0.1 --jobs 100000
refused "--jobs = 100000: must be in [1, 1024]" sweep patients -q patients.csv --jobs 100000
refused "--jobs = 100000: must be in [1, 1024]" tradeoff -q --jobs 100000
refused "= 2001 x 11 x 11: at most 10001 designs in one grid" sweep heights -q --from 0.5 --to 2.5 --step 0.001 \
  --thigh-ratio 0.2:0.3:0.01 --shank-ratio 0.2:0.3:0.01
printf 'id,height_m\nM\xfcller,1.75\n' > latin1.csv
refused "latin1.csv:2 column id = M\xFCller: is not UTF-8 text" sweep patients -q latin1.csv
: > regular
refused "-o = regular: exists and is not a directory" design -q -o regular
refused "--height = 0x1.cp0: must be a decimal number" linkage -q --height 0x1.cp0
refused "--starts = 0x10: must be a decimal number" linkage -q --starts 0x10
refused "--config = $dir: is a directory, not a file" design --config "$dir" --print-config
refused "--alpha-max = 0x32: expected a number of degrees or auto" cam -q --timing timing.json --alpha-max 0x32
refused "--alpha = 0x32:0x33:1: expected A:B:STEP in degrees" sweep pressure -q --timing timing.json --alpha 0x32:0x33:1
refused "--precision = 0x3: expected comma-separated numbers" sensors -q --precision 0x3,5
refused "--min-pitch-radius-ratio = 10.0000000001: must be in (1, 10]" cam -q --timing timing.json --min-pitch-radius-ratio 10.0000000001
printf 'hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\n0x10,1,2,3\n' > hex.csv
refused "hex.csv:2 column hip_mean_deg = 0x10: must be a finite number" linkage -q --gait hex.csv
mkfifo twice.fifo
refused "--csv = twice.fifo: is also the file of -o" cam -q --timing timing.json --alpha-max 60 --no-cross-check -o twice.fifo --csv twice.fifo
(ulimit -f 10; "$synth" simulate-recording -q --seconds 5 -o big.csv > stdout 2> stderr; echo $? > rc)
rc=$(cat rc)
one_line_exit2 "ulimit -f 10: simulate-recording -o big.csv" "-o = big.csv: write failed: File too large"
[ ! -e big.csv ] || { echo "FAIL: ulimit -f left big.csv"; fail=$((fail+1)); }
# The semantic edge cases: refused with the bound that was missed.
refused "--alpha-max = 89: must be in [0.1, 85] deg" cam -q --timing timing.json --alpha-max 89
refused "--set: cam.alpha_max_deg = 89.9: must be in [0.1, 85] deg" design -q --set cam.alpha_max_deg=89.9 -o out
refused "--alpha = 50,50: 50 deg is given twice" tradeoff -q --alpha 50,50
refused "--thigh = 0.1 + 0.1 m: is the leg of a patient 0.407332 m tall" linkage -q --thigh 0.1 --shank 0.1
printf 'id,thigh_m,shank_m\nA,1.0,1.0\n' > long-legs.csv
refused "long-legs.csv:2 columns thigh_m, shank_m = 1 + 1 m: is the leg of a patient 4.07332 m tall" sweep patients -q long-legs.csv
awk -F, 'BEGIN { OFS = "," } NR > 1 { $4 = 0; $5 = 0 } { print }' rec.csv > silent.csv
refused "silent.csv: columns a_c1x, a_c1y = 0 at every sample: an accelerometer reads gravity at least" kinematics -q --recording silent.csv
awk -F, 'BEGIN { OFS = "," } NR == 1 { print $0 ",crank_deg"; next } { print $0 "," $2 * 360 / 2048 }' rec.csv > two-cranks.csv
refused "two-cranks.csv: header = crank_counts, crank_deg: give the crank angle once" kinematics -q --recording two-cranks.csv
# A message quoting a long value stays one short line, the reason kept.
refused "... (20008 bytes): cannot open file" linkage -q --gait "$(printf 'g%.0s' $(seq 20008))"
if [ -z "$(find . -name '.synth-staging-*' -o -name '.*.synth-*')" ]; then pass=$((pass+1)); else
  echo "FAIL: leftovers:"; find . -name '.synth-staging-*' -o -name '.*.synth-*'; fail=$((fail+1)); fi

echo "cli_hardening: $pass passed, $fail failed"
exit $((fail > 0))
