#!/usr/bin/env bash
# The same seed gives byte-identical JSON; another seed is allowed to differ.
set -eu
synth=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$synth" linkage -q --seed 11 --starts 40 --refine 3 -o "$dir/a.json" > /dev/null
"$synth" linkage -q --seed 11 --starts 40 --refine 3 -o "$dir/b.json" > /dev/null
if ! cmp -s "$dir/a.json" "$dir/b.json"; then echo "0 passed, 1 failed"; diff "$dir/a.json" "$dir/b.json" | head; exit 1; fi
# The timing stage has no randomness at all: same file in, same bytes out.
"$synth" timing -q --linkage "$dir/a.json" --json > "$dir/ta.json"
"$synth" timing -q --linkage "$dir/a.json" --json > "$dir/tb.json"
if ! cmp -s "$dir/ta.json" "$dir/tb.json"; then echo "1 passed, 1 failed"; diff "$dir/ta.json" "$dir/tb.json" | head; exit 1; fi
echo "2 passed, 0 failed"
