#!/usr/bin/env bash
# A sweep of the default design searched design by design (--independent)
# and as by default (heights scaled from each proportion's anchor, other
# proportions carried from the root; docs/sweeps.md "Designs by similarity" and
# "Designs carried across leg proportions"), with the default `synth
# linkage --height 1.75` measured in the same run as the baseline: wall
# times, their ratios, and the two tables compared (every design passing,
# J of the default sweep against the independent one's).
# Usage: [JOBS=2] bash benchmarks/sweep_benchmarks.sh [build/synth [GRID OPTIONS...]]
# (the grid: `synth sweep heights` options; default its 39 heights 1.37-2.13 m).
set -eu
synth=${1:-build/synth}
shift || true
grid=("$@")
jobs=${JOBS:-2}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/wall_time.sh"
linkage=$(median3 "$synth" linkage -q --height 1.75 -o "$dir/l.json")
independent=$(seconds "$synth" sweep heights -q ${grid[@]+"${grid[@]}"} --independent --jobs "$jobs" -o "$dir/independent.json")
default=$(seconds "$synth" sweep heights -q ${grid[@]+"${grid[@]}"} --jobs "$jobs" -o "$dir/default.json")
n=$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1]))["rows"]))' "$dir/default.json")
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }
printf '%-62s %9s %10s\n' "what" "seconds" "x linkage"
printf '%-62s %9.2f %10s\n' "synth linkage --height 1.75 (defaults; median of 3)" "$linkage" "1.0"
printf '%-62s %9.2f %10s\n' "synth sweep heights --independent, $n designs, $jobs jobs" "$independent" "$(ratio "$independent" "$linkage")"
printf '%-62s %9.2f %10s\n' "synth sweep heights (the default), $n designs, $jobs jobs" "$default" "$(ratio "$default" "$linkage")"
echo "independent / default: $(ratio "$independent" "$default")x"
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
dft, ind = (json.load(open(f"{d}/{n}.json"))["rows"] for n in ("default", "independent"))
key = lambda r: (r["height_m"], r["thigh_m"], r["shank_m"])
assert [key(r) for r in dft] == [key(r) for r in ind]
both = [(s, i) for s, i in zip(dft, ind) if s["passed"] and i["passed"]]
excess = [(s["sum_distance_m"] - i["sum_distance_m"]) / i["sum_distance_m"] for s, i in both]
print(f"passed every check: default {sum(r['passed'] for r in dft)}/{len(dft)}, independent {sum(r['passed'] for r in ind)}/{len(ind)}")
print(f"J default vs independent, relative: worst {max(excess):+.2e}, best {min(excess):+.2e}; "
      f"lower at {sum(e < -1e-6 for e in excess)} designs, within 1e-6 at {sum(abs(e) <= 1e-6 for e in excess)}, "
      f"higher by more than 1e-6 at {sum(e > 1e-6 for e in excess)}")
PY
