#!/usr/bin/env bash
# A sweep as a Slurm job array: task K of an array of N runs shard K/N of
#   synth sweep heights|patients ARGS... --shard K/N -o $SWEEP_DIR/shard-K-of-N.json
# and a dependent job joins the N files with synth sweep merge.
#
#   jid=$(sbatch --parsable --array=1-8 scripts/slurm_sweep.sh heights --from 1.37 --to 2.13 --step 0.01)
#   sbatch --dependency=afterok:$jid --wrap "synth sweep merge sweep-$jid/shard-*-of-8.json -o sweep.json --report sweep.html"
#
# The array is any contiguous range (--array=1-N or 0-(N-1); not a list or
# a step, which would leave shards unrun); the shard is the task's place in
# it. SWEEP_DIR (default sweep-JOBID in the submission folder) holds the
# shards; SYNTH names the binary (default: synth on PATH). Each task runs its
# designs on the CPUs Slurm gives it (--jobs SLURM_CPUS_PER_TASK) unless
# ARGS give --jobs. A task's exit status is synth's (3: none of its designs
# passed, so afterok holds the merge back; use afterany to merge anyway).
#SBATCH --job-name=synth-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=1G
#SBATCH --time=01:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

die() { echo "slurm_sweep.sh: $*" >&2; exit 2; }
whole() { [[ $2 =~ ^[0-9]+$ ]] || die "$1 = '$2': expected a whole number"; }

[ $# -ge 1 ] || die "usage: sbatch --array=1-N scripts/slurm_sweep.sh heights|patients [ARGS...]"
kind=$1; shift
[ "$kind" = heights ] || [ "$kind" = patients ] || die "sweep = '$kind': expected heights or patients"
jobs=()
for a in "$@"; do
  case $a in
    --shard|--shard=*|-o|--output|--output=*) die "$a: the script sets --shard and -o from the array" ;;
    --jobs|--jobs=*) jobs=(none) ;;
  esac
done

[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array=1-N"
id=$SLURM_ARRAY_TASK_ID
whole SLURM_ARRAY_TASK_ID "$id"
# The array's range: MIN and MAX when Slurm gives them, else 1..COUNT.
if [ -n "${SLURM_ARRAY_TASK_MIN:-}" ] || [ -n "${SLURM_ARRAY_TASK_MAX:-}" ]; then
  [ -n "${SLURM_ARRAY_TASK_MIN:-}" ] && [ -n "${SLURM_ARRAY_TASK_MAX:-}" ] || die "SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX go together"
  whole SLURM_ARRAY_TASK_MIN "$SLURM_ARRAY_TASK_MIN"
  whole SLURM_ARRAY_TASK_MAX "$SLURM_ARRAY_TASK_MAX"
  min=$((10#$SLURM_ARRAY_TASK_MIN)); max=$((10#$SLURM_ARRAY_TASK_MAX))
elif [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  whole SLURM_ARRAY_TASK_COUNT "$SLURM_ARRAY_TASK_COUNT"
  min=1; max=$((10#$SLURM_ARRAY_TASK_COUNT))
else
  die "neither SLURM_ARRAY_TASK_MIN/MAX nor SLURM_ARRAY_TASK_COUNT is set: not a job-array task"
fi
[ "$min" -le "$max" ] || die "array $min-$max: the first task id is above the last"
n=$((max - min + 1))
if [ -n "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  whole SLURM_ARRAY_TASK_COUNT "$SLURM_ARRAY_TASK_COUNT"
  [ "$((10#$SLURM_ARRAY_TASK_COUNT))" -eq "$n" ] ||
    die "array $min-$max has $SLURM_ARRAY_TASK_COUNT tasks, not $n: give a contiguous range (--array=$min-$max), not a list or a step"
fi
id=$((10#$id))
[ "$id" -ge "$min" ] && [ "$id" -le "$max" ] || die "task id $id is outside the array $min-$max"
k=$((id - min + 1))

dir=${SWEEP_DIR:-sweep-${SLURM_ARRAY_JOB_ID:-local}}
mkdir -p "$dir"
[ ${#jobs[@]} -gt 0 ] || jobs=(--jobs "${SLURM_CPUS_PER_TASK:-1}")
[ "${jobs[0]}" != none ] || jobs=()
echo "slurm_sweep.sh: task $id of array $min-$max: shard $k/$n" >&2
exec "${SYNTH:-synth}" sweep "$kind" "$@" "${jobs[@]}" --shard "$k/$n" -o "$dir/shard-$k-of-$n.json"
