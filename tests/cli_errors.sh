#!/usr/bin/env bash
# Bad input: one clear line naming the field, exit status 2, no output file.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
expect_error() {  # expect_error NEEDLE ARGS...
  local needle=$1; shift
  local out="$dir/out.json"
  rm -f "$out"
  "$synth" linkage -q -o "$out" "$@" >"$dir/stdout" 2>"$dir/stderr"
  local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL ($*): exit $rc, expected 2"; fail=$((fail+1)); return; fi
  if ! grep -q -- "$needle" "$dir/stderr"; then echo "FAIL ($*): stderr lacks '$needle':"; cat "$dir/stderr"; fail=$((fail+1)); return; fi
  if [ "$(wc -l < "$dir/stderr")" -ne 1 ]; then echo "FAIL ($*): more than one line on stderr"; cat "$dir/stderr"; fail=$((fail+1)); return; fi
  if [ -e "$out" ] || [ -e "$out.tmp" ]; then echo "FAIL ($*): output file written"; fail=$((fail+1)); return; fi
  pass=$((pass+1))
}
printf 'hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\n20,5,5,4\n10,5,x,4\n' > "$dir/bad.csv"
printf '0,0\n1,0\n1,1\n0,1\n' > "$dir/four.csv"
printf '0,0\n1,0\n1,oops\n0,1\n0.5,2\n' > "$dir/badpts.csv"
printf '{"hip_flexion_deg": {"mean": [1,2], "sd": [1,1]}}' > "$dir/short.json"

expect_error "--frobnicate" --frobnicate
expect_error "--height" --height abc
expect_error "--height = nan" --height nan
expect_error "--height = 3" --height 3
expect_error "--height = 0.2" --height 0.2
expect_error "--seed" --seed 1.5
expect_error "--seed" --seed -3
expect_error "--starts" --starts 0
expect_error "--shank" --thigh 0.4
expect_error "--pivot-region" --pivot-region nowhere
expect_error "--objective" --objective speed
expect_error "bad.csv:3 column knee_mean_deg" --gait "$dir/bad.csv"
expect_error "short.json: knee_flexion_deg: missing" --gait "$dir/short.json"
expect_error "--gait = $dir/missing.json" --gait "$dir/missing.json"
expect_error "at least 5 distinct target points" --points "$dir/four.csv"
expect_error "badpts.csv:3 y" --points "$dir/badpts.csv"
expect_error "--open" --open

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
