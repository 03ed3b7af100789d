#!/usr/bin/env bash
# A cam bound the cam-aware search cannot meet exits 3 with nothing
# written, and names the nearest machine it reached as the exact stages
# judge it: that linkage's cam at the walk's alpha_max, every check
# passing, its pivot distance within 5 % of the cam model's bound (the
# model and the exact stage agree) and above the bound asked for.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$synth" design -q --set cam.max_pivot_distance_m=0.2 --set linkage.starts=10 --set linkage.refine=2 \
  --set cam.direction=ccw -o "$dir/d" > "$dir/out" 2> "$dir/err"
rc=$?
[ $rc -eq 3 ] || { echo "FAIL: exit $rc, expected 3"; cat "$dir/err"; exit 1; }
[ ! -e "$dir/d" ] || { echo "FAIL: an infeasible design wrote $dir/d"; exit 1; }
python3 - "$dir/err" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
print(text.strip().splitlines()[-1])
model = re.search(r"its cam model came nearest at alpha_max ([0-9.]+) deg with pivot distance <= ([0-9.]+) m", text)
exact = re.search(r"judged by the exact stages, that linkage \(J ([0-9.]+) m\) makes a machine that passes every check "
                  r"at alpha_max ([0-9.]+) deg with a cam of pivot distance ([0-9.]+) m and base radius ([0-9.]+) m", text)
failures = []
if not model: failures.append("the cam model's nearest figures named")
if not exact: failures.append("the exact stages' machine named, every check passing")
if model and exact:
    alpha_model, pivot_model = float(model.group(1)), float(model.group(2))
    J, alpha, pivot, base = (float(g) for g in exact.groups())
    if not (alpha_model <= alpha <= alpha_model + 0.01): failures.append(f"alpha {alpha} is the walk's {alpha_model} rounded up")
    if not (0.2 < pivot <= 1.05 * pivot_model): failures.append(f"exact pivot {pivot} in (0.2, 1.05 x {pivot_model}] m")
    if not (0 < base < pivot and J > 0): failures.append(f"base radius {base}, J {J}")
if failures:
    print("FAIL: " + "; ".join(failures)); sys.exit(1)
PY
[ $? -eq 0 ] || exit 1
echo "1 passed, 0 failed"
