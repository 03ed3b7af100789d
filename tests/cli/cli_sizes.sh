#!/usr/bin/env bash
# Input sizes: every command handles a large input or refuses it at its
# documented limit (exit 2, one line naming the file); none crashes.
set -u
synth=$1
data=$(cd "$(dirname "$0")/../.." && pwd)/data
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0; pass=0
check() {  # check NAME WANT_RC NEEDLE CMD... (NEEDLE matched in stderr when non-empty)
  local name=$1 want=$2 needle=$3; shift 3
  "$@" >"$dir/stdout" 2>"$dir/stderr"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then echo "FAIL ($name): exit $rc, expected $want"; tail -3 "$dir/stderr"; fail=$((fail+1)); return; fi
  if [ -n "$needle" ] && ! grep -q -- "$needle" "$dir/stderr"; then
    echo "FAIL ($name): stderr lacks '$needle':"; cat "$dir/stderr"; fail=$((fail+1)); return
  fi
  pass=$((pass+1))
}
python3 - "$dir" "$data/normative_gait_young.json" <<'PY'
import json, math, sys
d = sys.argv[1]
for n in (120, 121, 1000, 1001):  # a closed ellipse of n distinct points
    with open(f"{d}/e{n}.csv", "w") as f:
        for i in range(n):
            t = 2 * math.pi * i / n
            f.write(f"{0.3 * math.cos(t)},{-0.8 + 0.1 * math.sin(t)}\n")
g = json.load(open(sys.argv[2]))
def resample(a, n):
    m = len(a); out = []
    for i in range(n):
        x = i * (m - 1) / (n - 1); k = min(int(x), m - 2); f = x - k
        out.append(a[k] * (1 - f) + a[k + 1] * f)
    return out
for n in (122, 1001, 1002, 100000):
    t = {k: {"mean": resample(g[k]["mean"], n), "sd": resample(g[k]["sd"], n)}
         for k in ("hip_flexion_deg", "knee_flexion_deg")}
    json.dump(t, open(f"{d}/g{n}.json", "w"))
PY
# 121 points and 122 gait samples crashed (SIGSEGV): the search sampled each
# start's curve at 120 points, fewer than the targets, and kept no design.
check "120 points" 0 "" "$synth" linkage -q --starts 3 --refine 1 --points "$dir/e120.csv" -o "$dir/o.json"
check "121 points" 0 "" "$synth" linkage -q --starts 3 --refine 1 --points "$dir/e121.csv" -o "$dir/o.json"
# A resampled gait table need not pass every condition (exit 3), but it is searched and written.
rm -f "$dir/o.json"
check "122 gait samples" 3 "no design satisfies every condition; closest misses .* deg (bound .* deg)" "$synth" linkage -q --starts 3 --refine 1 --gait "$dir/g122.json" -o "$dir/o.json"
if [ -s "$dir/o.json" ]; then pass=$((pass+1)); else echo "FAIL (122 gait samples): no closest design written"; fail=$((fail+1)); fi
# The limits: 1000 target points, 1001 gait samples (1000 distinct targets).
check "1001 points" 2 "e1001.csv = 1001 points: at most 1000 target points" "$synth" linkage -q --points "$dir/e1001.csv"
check "1002 gait samples" 2 "g1002.json: hip_flexion_deg.mean = 1002 samples: at most 1001" "$synth" linkage -q --gait "$dir/g1002.json"
check "10^5 gait samples" 2 "at most 1001" "$synth" linkage -q --gait "$dir/g100000.json"
check "1001 gait samples, timing" 2 "at most 1001" "$synth" timing -q --linkage "$(dirname "$0")/../data/linkage-H1.75.json" --gait "$dir/g1002.json"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
