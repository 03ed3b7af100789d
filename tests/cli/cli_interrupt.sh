#!/usr/bin/env bash
# An interrupted `synth design` leaves no partial design: DIR holds the
# whole design (design.json, report.html, cam.dxf, bom.csv, each complete) or none
# of it, and after SIGINT/SIGTERM no staging folder or temporary file.
# SIGKILL cannot be caught; its hidden staging folder is removed by the
# next run into DIR. Kills are spread over the run, most near its end,
# where the files are written.
set -u
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# The stages one after the other: what is interrupted is the writing, and a
# short run keeps 18 kills (and their sanitized run) quick.
args=(design -q --config "$(dirname "$0")/../../data/design-sequential.json" --set linkage.starts=30 --set linkage.refine=2)
fail=0; runs=0; whole=0; none=0
# The length of a run: the faster of two (the first also warms the caches).
total_ms=0
for k in 1 2; do
  t0=$(date +%s%N)
  "$synth" "${args[@]}" -o "$dir/full" > /dev/null || { echo "FAIL: the uninterrupted run"; exit 1; }
  t=$(( ($(date +%s%N) - t0) / 1000000 ))
  if [ $total_ms -eq 0 ] || [ $t -lt $total_ms ]; then total_ms=$t; fi
done
check() {  # check OUT CAUGHT
  local out=$1 caught=$2 n=0
  for f in design.json report.html cam.dxf bom.csv; do [ -e "$out/$f" ] && n=$((n+1)); done
  if [ $n -eq 4 ]; then
    tail -c 2 "$out/design.json" | grep -q '}' &&
    tail -c 8 "$out/report.html" | grep -q '</html>' &&
    tail -n 1 "$out/cam.dxf" | grep -q 'EOF' &&
    cmp -s "$out/bom.csv" "$dir/full/bom.csv" || { echo "FAIL: $out: a design file is incomplete"; fail=1; }
    whole=$((whole+1))
  elif [ $n -eq 0 ]; then
    none=$((none+1))
  else
    echo "FAIL: $out holds $n of the 4 design files"; ls -la "$out"; fail=1
  fi
  if [ "$caught" = yes ] && [ -d "$out" ] && [ -n "$(find "$out" -name '.synth-staging-*' -o -name '.*.synth-*')" ]; then
    echo "FAIL: $out: leftovers after a caught signal:"; find "$out"; fail=1
  fi
}
for sig in INT TERM KILL; do
  for percent in 50 85 90 94 97 100; do
    out="$dir/$sig-$percent"
    mkdir -p "$out"
    "$synth" "${args[@]}" -o "$out" > /dev/null 2>&1 &
    pid=$!
    sleep "$(awk -v t="$total_ms" -v p="$percent" 'BEGIN { printf "%.3f", t * p / 100000 }')"
    kill -s "$sig" "$pid" 2> /dev/null
    wait "$pid"
    rc=$?
    if [ $rc -ne 0 ] && [ $rc -lt 128 ]; then echo "FAIL: $sig at $percent %: exit $rc"; fail=1; fi
    check "$out" "$([ "$sig" = KILL ] && echo no || echo yes)"
    runs=$((runs+1))
  done
done
# The next run into a folder a SIGKILL left cleans the stale staging.
"$synth" "${args[@]}" -o "$dir/KILL-97" > /dev/null 2>&1 || { echo "FAIL: rerun after SIGKILL"; fail=1; }
if [ -n "$(find "$dir/KILL-97" -name '.synth-staging-*')" ]; then echo "FAIL: stale staging kept"; fail=1; fi
check "$dir/KILL-97" yes
[ $fail -eq 0 ] && echo "$runs interrupted runs: $whole left a whole design, $none none, no partial file"
exit $fail
