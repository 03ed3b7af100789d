#!/usr/bin/env bash
# scripts/slurm_sweep.sh without Slurm: SLURM_ARRAY_TASK_* set by hand for
# every task of small arrays (starting at 1, at 0, or given by COUNT only).
# Every task gets its own shard K/N and file, every case lands in exactly
# one shard, a task outside the array (or a list/step array) is refused
# with a clear message, and two tasks of a real sweep merge into the rows of
# the same sweep run whole.
set -u
synth=$1
here=$(cd "$(dirname "$0")" && pwd)
script="$here/../../scripts/slurm_sweep.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
fail=0; pass=0
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_JOB_ID SLURM_CPUS_PER_TASK
# A stand-in for synth that records the arguments each task gives it.
printf '#!/usr/bin/env bash\nprintf "%%s\\n" "$@" > "%s/args-$SLURM_ARRAY_TASK_ID"\n' "$dir" > fake-synth
chmod +x fake-synth

# task ID MIN MAX COUNT [ARGS...]: one task of an array (empty: the variable unset).
task() {
  local id=$1 min=$2 max=$3 count=$4; shift 4
  env ${id:+SLURM_ARRAY_TASK_ID=$id} ${min:+SLURM_ARRAY_TASK_MIN=$min} ${max:+SLURM_ARRAY_TASK_MAX=$max} \
    ${count:+SLURM_ARRAY_TASK_COUNT=$count} SLURM_ARRAY_JOB_ID=77 SLURM_CPUS_PER_TASK=3 "$@"
}
# array FIRST LAST MIN MAX COUNT: runs every task FIRST..LAST with the stand-in; checks the shards.
array() {
  local first=$1 last=$2 min=$3 max=$4 count=$5 i
  rm -f args-*
  for ((i = first; i <= last; i++)); do
    task "$i" "$min" "$max" "$count" SYNTH="$dir/fake-synth" SWEEP_DIR="$dir/out" bash "$script" heights --from 1.5 --to 1.9 2> /dev/null ||
      { echo "FAIL: task $i of array $first-$last (MIN '$min' MAX '$max' COUNT '$count') exited $?"; fail=$((fail+1)); return; }
  done
  if python3 - "$first" "$last" "$dir" <<'PY'; then pass=$((pass+1)); else fail=$((fail+1)); fi
import glob, sys
first, last, d = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
n = last - first + 1
seen = {}
for t in range(first, last + 1):
    a = open(f"{d}/args-{t}").read().split("\n")[:-1]
    assert a[:4] == ["sweep", "heights", "--from", "1.5"], a
    shard, out, jobs = a[a.index("--shard") + 1], a[a.index("-o") + 1], a[a.index("--jobs") + 1]
    assert jobs == "3", a
    k, nn = map(int, shard.split("/"))
    assert nn == n and 1 <= k <= n, (t, shard)
    assert out == f"{d}/out/shard-{k}-of-{n}.json", (t, out)
    assert k not in seen, f"tasks {seen[k]} and {t} both run shard {shard}"
    seen[k] = t
assert sorted(seen) == list(range(1, n + 1)), seen
PY
}
array 1 5 1 5 5    # --array=1-5
array 0 3 0 3 4    # --array=0-3
array 1 3 "" "" 3  # COUNT only: 1..COUNT
array 7 7 7 7 1    # a single task

# refused TASK MIN MAX COUNT NEEDLE [ARGS...]: the script exits 2 with NEEDLE on stderr and runs nothing.
refused() {
  local id=$1 min=$2 max=$3 count=$4 needle=$5; shift 5
  rm -f args-*
  task "$id" "$min" "$max" "$count" SYNTH="$dir/fake-synth" SWEEP_DIR="$dir/out" bash "$script" "$@" 2> err
  local rc=$?
  if [ $rc -ne 2 ] || ! grep -qF -- "$needle" err || ls args-* > /dev/null 2>&1; then
    echo "FAIL: refused ($needle): exit $rc"; cat err; fail=$((fail+1)); return
  fi
  pass=$((pass+1))
}
refused 6 1 5 5 "task id 6 is outside the array 1-5" heights
refused 0 1 5 5 "task id 0 is outside the array 1-5" heights
refused 4 "" "" 3 "task id 4 is outside the array 1-3" heights
refused 3 1 9 5 "array 1-9 has 5 tasks, not 9: give a contiguous range" heights
refused "" 1 5 5 "SLURM_ARRAY_TASK_ID is not set" heights
refused 1 "" "" "" "not a job-array task" heights
refused x 1 5 5 "SLURM_ARRAY_TASK_ID = 'x': expected a whole number" heights
refused 1 1 2 2 "--shard: the script sets --shard and -o" heights --shard 1/2
refused 1 1 2 2 "-o: the script sets --shard and -o" patients p.csv -o mine.json
refused 1 1 2 2 "sweep = 'pressure': expected heights or patients" pressure

# Every patient in exactly one shard, with synth itself: seven patients, an array 0-4 (short designs: they may fail).
printf 'id,height_m\n' > seven.csv
for i in 1 2 3 4 5 6 7; do echo "p$i,1.$((50 + 5 * i))" >> seven.csv; done
tiny=(--config "$here/../../data/design-sequential.json" --set linkage.starts=2 --set linkage.refine=1 --set cam.samples=360 -q)
for t in 0 1 2 3 4; do
  task "$t" 0 4 5 SYNTH="$synth" SWEEP_DIR="$dir/seven" bash "$script" patients seven.csv "${tiny[@]}" > /dev/null 2>&1
  rc=$?
  [ $rc -eq 0 ] || [ $rc -eq 3 ] || { echo "FAIL: seven patients, task $t: exit $rc"; fail=$((fail+1)); }
done
"$synth" sweep merge -q seven/shard-*-of-5.json -o seven.json > /dev/null 2>&1
rc=$?
if { [ $rc -eq 0 ] || [ $rc -eq 3 ]; } && python3 - <<'PY'; then pass=$((pass+1)); else echo "FAIL: seven patients over 5 tasks (merge exit $rc)"; fail=$((fail+1)); fi
import glob, json
ids = [r["id"] for f in sorted(glob.glob("seven/shard-*-of-5.json")) for r in json.load(open(f))["rows"]]
assert sorted(ids) == [f"p{i}" for i in range(1, 8)], ids
assert [r["id"] for r in json.load(open("seven.json"))["rows"]] == [f"p{i}" for i in range(1, 8)]
PY

# A real sweep through the script, two tasks, merged: the rows of the whole run.
cheap=(--from 1.6 --to 1.9 --step 0.15 --config "$here/../../data/design-sequential.json" --set linkage.starts=20 --set linkage.refine=1
       --set cam.samples=720 -q)
"$synth" sweep heights "${cheap[@]}" -o whole.json > /dev/null || { echo "FAIL: whole sweep"; exit 1; }
for t in 1 2; do
  task "$t" 1 2 2 SYNTH="$synth" SWEEP_DIR="$dir/real" bash "$script" heights "${cheap[@]}" > /dev/null 2>&1 ||
    { echo "FAIL: real task $t"; fail=$((fail+1)); }
done
"$synth" sweep merge real/shard-*-of-2.json -o merged.json > /dev/null || { echo "FAIL: merge"; fail=$((fail+1)); }
if python3 -c '
import json
w, m = json.load(open("whole.json")), json.load(open("merged.json"))
assert len(w["rows"]) == 3 and all(r["passed"] for r in w["rows"]), w["rows"]
assert m["rows"] == w["rows"], "merged rows differ from the whole run"
assert [len(json.load(open(f"real/shard-{k}-of-2.json"))["rows"]) for k in (1, 2)] == [2, 1]
'; then pass=$((pass+1)); else echo "FAIL: real sweep through the script"; fail=$((fail+1)); fi
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
