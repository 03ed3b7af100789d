#!/usr/bin/env bash
# The 39-height sweep (1.37-2.13 m, step 0.02, the default design) searched
# height by height (--independent) and by similarity (the default: the
# middle height searched, scaled to the others and re-checked), with the
# default `synth linkage --height 1.75` measured in the same run as the
# baseline: wall times, their ratios, and the two tables compared (every
# design passing, J of the similar sweep against the independent one's).
# Usage: [JOBS=2] bash benchmarks/sweep_benchmarks.sh [build/synth]
set -eu
synth=${1:-build/synth}
jobs=${JOBS:-2}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/wall_time.sh"
linkage=$(median3 "$synth" linkage -q --height 1.75 -o "$dir/l.json")
independent=$(seconds "$synth" sweep heights -q --independent --jobs "$jobs" -o "$dir/independent.json")
similar=$(seconds "$synth" sweep heights -q --jobs "$jobs" -o "$dir/similar.json")
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }
printf '%-58s %9s %10s\n' "what" "seconds" "x linkage"
printf '%-58s %9.2f %10s\n' "synth linkage --height 1.75 (defaults; median of 3)" "$linkage" "1.0"
printf '%-58s %9.2f %10s\n' "synth sweep heights --independent, 39 designs, $jobs jobs" "$independent" "$(ratio "$independent" "$linkage")"
printf '%-58s %9.2f %10s\n' "synth sweep heights (similar), 39 designs, $jobs jobs" "$similar" "$(ratio "$similar" "$linkage")"
echo "independent / similar: $(ratio "$independent" "$similar")x"
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
sim, ind = (json.load(open(f"{d}/{n}.json"))["rows"] for n in ("similar", "independent"))
assert [r["height_m"] for r in sim] == [r["height_m"] for r in ind]
excess = [(s["sum_distance_m"] - i["sum_distance_m"]) / i["sum_distance_m"] for s, i in zip(sim, ind)]
print(f"passed every check: similar {sum(r['passed'] for r in sim)}/{len(sim)}, independent {sum(r['passed'] for r in ind)}/{len(ind)}")
print(f"J similar vs independent, relative: worst {max(excess):+.2e}, best {min(excess):+.2e}; "
      f"lower at {sum(e < -1e-6 for e in excess)} heights, within 1e-6 at {sum(abs(e) <= 1e-6 for e in excess)}, "
      f"higher by more than 1e-6 at {sum(e > 1e-6 for e in excess)}")
PY
