#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++, ASan + UBSan) and runs each for a
# bounded time (FUZZ_SECONDS, default 20) from a seed corpus. Any crash,
# sanitizer report or exception other than InputError fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
# clang++ and its libFuzzer runtime (Debian: clang, libclang-rt-14-dev).
if ! command -v clang++ > /dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a > /dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends clang libclang-rt-14-dev
fi
jobs=$(nproc 2>/dev/null || echo 2)
seconds=${FUZZ_SECONDS:-20}
CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" \
  -DSYNTH_FUZZ=ON -DSYNTH_BUILD_TESTS=OFF -DSYNTH_BUILD_BENCHMARKS=OFF > /dev/null
targets=(fuzz_gait_json fuzz_gait_csv fuzz_points_csv fuzz_csv_table fuzz_linkage_json fuzz_timing_json fuzz_design_config
         fuzz_sweep_shard fuzz_tradeoff_shard fuzz_cam_timing fuzz_accel_params fuzz_recording fuzz_patients_csv)
cmake --build build-fuzz -j"$jobs" --target "${targets[@]}"
corpus=build-fuzz/corpus
mkdir -p "$corpus"
seed() { mkdir -p "$corpus/$1"; cp "$2" "$corpus/$1/"; }
seed fuzz_gait_json data/normative_gait_young.json
printf 'hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg\n20,5,5,4\n10,5,8,4\n0,5,20,4\n-10,5,50,4\n0,5,60,4\n10,5,40,4\n20,5,20,4\n25,5,5,4\n' > "$corpus/gait.csv"
seed fuzz_gait_csv "$corpus/gait.csv"
printf 'x_m,y_m\n0,0\n1,0\n1,1\n0,1\n0.5,2\n' > "$corpus/points.csv"
seed fuzz_points_csv "$corpus/points.csv"
seed fuzz_csv_table "$corpus/points.csv"
seed fuzz_linkage_json tests/data/linkage-H1.75.json
# The cases of issue 13: BOM and CRLF, a repeated column, a repeated point,
# a negative link, wrong JSON types, shards of an incomplete or mixed set.
printf '\xef\xbb\xbfx_m,y_m\r\n0,0\r\n1,0\r\n1,1\r\n0,1\r\n0,0\r\n1,0\r\n' > "$corpus/points-bom.csv"
seed fuzz_points_csv "$corpus/points-bom.csv"
printf 'a,b,a\n1,2,3\n' > "$corpus/dupcol.csv"
seed fuzz_csv_table "$corpus/dupcol.csv"
printf '\xef\xbb\xbfid,height_m\r\nP1,1.62\r\n# ward 2\r\nP2,1.91\r\n' > "$corpus/patients.csv"
printf 'id,thigh_m,shank_m\nA,0.41,0.44\nB,0.38,0.37\nA,0.4,0.4\n' > "$corpus/patients-legs.csv"
seed fuzz_patients_csv "$corpus/patients.csv"
seed fuzz_patients_csv "$corpus/patients-legs.csv"
python3 - "$corpus" tests/data/linkage-H1.75.json <<'PY'
import json, sys
c, fixture = sys.argv[1], sys.argv[2]
d = json.load(open(fixture)); d["linkage"]["crank_m"] = -d["linkage"]["crank_m"]
json.dump(d, open(f"{c}/negcrank.json", "w"))
row = {"height_m": 1.75, "thigh_m": 0.42875, "shank_m": 0.4305, "passed": "maybe", "crank_m": "0.12"}
json.dump({"input": {"config": {}, "shard": "1/2"}, "rows": [row]}, open(f"{c}/shard-types.json", "w"))
ok = dict(row, passed=False, crank_m=0.12, failure="stage cam")
json.dump([{"input": {"config": {}, "shard": "1/3"}, "rows": [ok]},
           {"input": {"config": {}, "shard": "2/2"}, "rows": [dict(ok, height_m=1.8)]}], open(f"{c}/shards-mixed.json", "w"))
cell = {"alpha_max_deg": 50.0, "max_pivot_distance_m": 0.5, "max_base_radius_m": 0.15, "passed": True, "sum_distance_m": 0.05,
        "max_pressure_angle_deg": 49.9, "pivot_distance_m": 0.3, "base_radius_m": 0.1, "cam_direction": "ccw"}
def grid(k, n, cells):
    return {"kind": "tradeoff", "cells": cells, "input": {"alpha_deg": [50.0], "size_bounds": [[0.5, 0.15], [0.6, 0.2]],
            "config": {"linkage": {"height_m": 1.75}, "cam": {"follower_length_m": 0.2, "roller_ratio": 0.2}}, "shard": f"{k}/{n}"}}
json.dump([grid(1, 2, [cell]), grid(2, 2, [dict(cell, max_pivot_distance_m=0.6, max_base_radius_m=0.2, passed=False, failure="x")])],
          open(f"{c}/tradeoff-shards.json", "w"))
json.dump(grid(1, 1, [cell, dict(cell, max_pivot_distance_m=0.6, sum_distance_m="0.05")]), open(f"{c}/tradeoff-types.json", "w"))
json.dump({"crank": 35, "pedal": 15, "calf": 40, "thigh": 40, "rc1": [-10, -5], "rc2": [-30, -5],
           "rt1": [-10, -5], "rt2": [-30, -5], "g": 980}, open(f"{c}/params.json", "w"))
json.dump({"crank": "35", "pedal": -15, "calf": 40, "thigh": 40, "rc1": [-10], "rc2": [-30, -5],
           "rt1": [-10, -5], "rt2": [-10, -5], "g": 980}, open(f"{c}/params-bad.json", "w"))
PY
seed fuzz_linkage_json "$corpus/negcrank.json"
# The second round (issue 31): nesting past the depth limit, a repeated key,
# bytes that are not UTF-8, a subnormal and a hexadecimal cell.
python3 - "$corpus" <<'PY'
import sys
c = sys.argv[1]
open(f"{c}/deep.json", "w").write('{"linkage": {"starts": ' + "[" * 5000 + "]" * 5000 + "}}")
open(f"{c}/twice.json", "w").write('{"linkage": {"starts": 10}, "linkage": {"refine": 3}}')
open(f"{c}/latin1.csv", "wb").write(b"id,height_m\nM\xfcller,1.75\n")
open(f"{c}/odd-numbers.csv", "w").write("x_m,y_m\n1e-320,0x10\n0,1\n1,1\n1,0\n")
PY
for t in fuzz_linkage_json fuzz_timing_json fuzz_design_config fuzz_sweep_shard fuzz_tradeoff_shard fuzz_cam_timing fuzz_accel_params fuzz_gait_json; do
  seed $t "$corpus/deep.json"; seed $t "$corpus/twice.json"
done
seed fuzz_patients_csv "$corpus/latin1.csv"
for t in fuzz_points_csv fuzz_csv_table fuzz_recording fuzz_gait_csv; do seed $t "$corpus/odd-numbers.csv"; done
seed fuzz_sweep_shard "$corpus/shard-types.json"
seed fuzz_sweep_shard "$corpus/shards-mixed.json"
seed fuzz_tradeoff_shard "$corpus/tradeoff-shards.json"
seed fuzz_tradeoff_shard "$corpus/tradeoff-types.json"
seed fuzz_accel_params "$corpus/params.json"
seed fuzz_accel_params "$corpus/params-bad.json"
if [ -x build/synth ]; then
  build/synth timing -q --linkage tests/data/linkage-H1.75.json -o "$corpus/timing.json"
  seed fuzz_timing_json "$corpus/timing.json"
  seed fuzz_cam_timing "$corpus/timing.json"
  build/synth design --print-config > "$corpus/config.json"
  seed fuzz_design_config "$corpus/config.json"
  build/synth simulate-recording -q --seconds 0.5 -o "$corpus/recording.csv"
  seed fuzz_recording "$corpus/recording.csv"
  awk -F, 'BEGIN { OFS = "," } NR > 1 { $1 = $1 * 1e9 } { print }' "$corpus/recording.csv" > "$corpus/recording-ns.csv"
  seed fuzz_recording "$corpus/recording-ns.csv"
  # A gap of a million periods (filling it once asked for 2 GB).
  awk -F, 'BEGIN { OFS = "," } NR > 20 { $1 = $1 + 5000 } { print }' "$corpus/recording.csv" > "$corpus/recording-gap.csv"
  seed fuzz_recording "$corpus/recording-gap.csv"
  build/synth sweep heights -q --from 1.75 --to 1.75 --set linkage.starts=5 --set linkage.refine=1 --shard 1/1 \
    -o "$corpus/shard.json" > /dev/null || true
  if [ -s "$corpus/shard.json" ]; then seed fuzz_sweep_shard "$corpus/shard.json"; fi
  build/synth sweep patients -q "$corpus/patients.csv" --set linkage.starts=5 --set linkage.refine=1 --shard 1/2 \
    -o "$corpus/patients-shard.json" > /dev/null || true
  if [ -s "$corpus/patients-shard.json" ]; then seed fuzz_sweep_shard "$corpus/patients-shard.json"; fi
fi
export ASAN_OPTIONS=detect_leaks=0
for t in "${targets[@]}"; do
  mkdir -p "$corpus/$t"
  echo "fuzzing $t for ${seconds} s" >&2
  build-fuzz/tests/fuzz/"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=200000 -artifact_prefix=build-fuzz/ "$corpus/$t" 2> "build-fuzz/$t.log" ||
    { tail -40 "build-fuzz/$t.log"; echo "FAIL: $t" >&2; exit 1; }
  grep -E "^(#[0-9]+|Done)" "build-fuzz/$t.log" | tail -1 >&2
done
echo "all fuzz targets ran clean" >&2
