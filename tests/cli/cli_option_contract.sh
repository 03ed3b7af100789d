#!/usr/bin/env bash
# The option contract: every numeric option of every command, given nan,
# inf, -inf, -1, 0, 1e308, 1e-308, 2^64, "", "x" or "1,2", exits 2 with one
# line on stderr naming that option and writes no output file. A value an
# option legitimately takes is skipped for it (SKIP, with the reason).
set -u
synth=$1
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0; skipped=0
values=(nan inf -inf -1 0 1e308 1e-308 18446744073709551616 "" x 1,2)
linkage="$here/../data/linkage-H1.75.json"
"$synth" timing -q --linkage "$linkage" -o "$dir/timing.json" > /dev/null || { echo "FAIL: timing fixture"; exit 1; }
"$synth" simulate-recording -q --seconds 1 -o "$dir/rec.csv" || { echo "FAIL: recording fixture"; exit 1; }

# contract "COMMAND..." OPTION "SKIPPED VALUES" [EXTRA ARGS...]
contract() {
  local cmd=$1 option=$2 skip=$3; shift 3
  local v out rc
  for v in "${values[@]}"; do
    if [[ " $skip " == *" ${v:-''} "* ]]; then skipped=$((skipped+1)); continue; fi
    out="$dir/out"
    rm -rf "$out" "$dir"/.out.synth-*
    # shellcheck disable=SC2086
    timeout 20 "$synth" $cmd -q "$@" "$option" "$v" -o "$out" >"$dir/stdout" 2>"$dir/stderr"
    rc=$?
    if [ $rc -ne 2 ]; then echo "FAIL ($cmd $option '$v'): exit $rc"; head -2 "$dir/stderr"; fail=$((fail+1)); continue; fi
    if [ "$(wc -l < "$dir/stderr")" -ne 1 ]; then echo "FAIL ($cmd $option '$v'): not one line"; cat "$dir/stderr"; fail=$((fail+1)); continue; fi
    if ! grep -q -- "$option" "$dir/stderr"; then echo "FAIL ($cmd $option '$v'): does not name $option:"; cat "$dir/stderr"; fail=$((fail+1)); continue; fi
    if [ -e "$out" ] || compgen -G "$dir/.out.synth-*" > /dev/null; then echo "FAIL ($cmd $option '$v'): output written"; fail=$((fail+1)); continue; fi
    pass=$((pass+1))
  done
}

# synth linkage
for o in --height --thigh --shank --starts --refine --min-transmission --band-sd --knee-margin --max-size; do
  contract linkage $o ""
done
contract linkage --seed "0"            # any whole number in [0, 2^64)
contract linkage --max-lag-range "0"   # 0: no limit
# synth timing
for o in --degree --follower-degree --continuity --degree-range --follower-degree-range; do
  contract timing $o "" --linkage "$linkage"
done
contract timing --p0-slope "-1 0 1e-308" --linkage "$linkage"       # any slope within +-100 deg/deg
contract timing --pin-start-weight "0 1e-308" --linkage "$linkage"  # 0: off; any weight >= 0
# synth cam and sweep pressure
for o in --alpha-max --max-pivot-distance --follower-length --samples --min-pitch-radius-ratio; do
  contract cam $o "" --timing "$dir/timing.json"
done
contract cam --roller-ratio "0 1e-308" --timing "$dir/timing.json"  # a knife edge or a thin roller
contract cam --shaft-radius "0 1e-308" --timing "$dir/timing.json"  # no shaft or a thin one
for o in --alpha --follower-length --samples --min-pitch-radius-ratio; do
  contract "sweep pressure" $o "" --timing "$dir/timing.json"
done
contract "sweep pressure" --roller-ratio "0 1e-308" --timing "$dir/timing.json"
# synth sweep heights
for o in --from --to --step --jobs --thigh-ratio --shank-ratio --shard; do
  contract "sweep heights" $o ""
done
# synth sweep patients (refused before any design runs)
printf 'id,height_m\nP1,1.75\n' > "$dir/patients.csv"
for o in --jobs --shard; do
  contract "sweep patients" $o "" "$dir/patients.csv"
done
# synth sensors and simulate-recording (the motion options are shared)
for o in --samples --separation --crank-length --pedal-length --calf-length --thigh-length --hip; do
  contract sensors $o ""
done
contract sensors --monte-carlo "0"   # 0: no Monte Carlo
contract sensors --seed "0"
contract sensors --precision "1,2"   # a list of precisions
contract sensors --crank-speed "-1"  # backwards pedalling
for o in --min-separation --offset-band; do
  contract sensors $o "" --optimize
done
contract sensors --joint-margin "0 1e-308" --optimize  # any margin up to half the shorter segment
for o in --separation --rate --seconds --counts-per-rev --crank-length; do
  contract simulate-recording $o ""
done
contract simulate-recording --noise "0 1e-308"  # noise-free or nearly
contract simulate-recording --seed "0"
contract simulate-recording --crank-speed "-1"
# synth tradeoff (refused before any design runs; the patient in the first one's linkage stage)
for o in --jobs --shard --height --thigh --shank; do
  contract tradeoff $o ""
done
contract tradeoff --alpha "1e-308 1,2"        # a tiny limit is a request to run (infeasible); 1,2: two limits
contract tradeoff --size-bounds "1e-308 1,2"  # a tiny cam likewise; 1,2: two bounds
# synth kinematics
for o in --counts-per-rev --window; do
  contract kinematics $o "" --recording "$dir/rec.csv"
done
# synth adjustable and synth family (refused before any design runs)
contract adjustable --from "" --to 1.8
contract adjustable --to "" --from 1.7
contract adjustable --step "" --from 1.7 --to 1.8
contract adjustable --nominal "" --from 1.7 --to 1.8
for o in --from --to --nominal; do
  contract family $o ""
done
echo "$pass passed, $fail failed, $skipped skipped"
[ $fail -eq 0 ]
