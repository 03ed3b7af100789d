#!/usr/bin/env bash
# docs_examples.sh SYNTH ROOT: every example marked quick in README.md and
# docs/*.md runs and exits as documented. An example is a ```sh block right
# after a line `<!-- quick: exit N -->`; each of its lines that starts with
# `synth ` is run (synth = argument 1) and must exit N. The blocks of one
# page run in order in one scratch folder, so a later block may read what an
# earlier one wrote; `data/` and `tests/` there are the checkout's.
set -u
synth=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail=0
ran=0
pages=("$root/README.md" "$root"/docs/*.md)
for page in "${pages[@]}"; do
  name=${page#$root/}
  dir="$scratch/$(echo "$name" | tr '/.' '__')"
  mkdir -p "$dir"
  ln -s "$root/data" "$dir/data"
  ln -s "$root/tests" "$dir/tests"
  want="" in_block=0 line_no=0
  while IFS= read -r line || [ -n "$line" ]; do
    line_no=$((line_no + 1))
    if [ $in_block -eq 1 ]; then
      case $line in
        '```'*) in_block=0; want=""; continue ;;
        'synth '*) ;;
        *) continue ;;
      esac
      args=${line#synth }
      # The examples are plain words: no quotes, globs or variables to expand.
      read -r -a argv <<< "$args"
      (cd "$dir" && "$synth" "${argv[@]}" > "$dir/last.out" 2> "$dir/last.err")
      got=$?
      ran=$((ran + 1))
      if [ "$got" != "$want" ]; then
        echo "FAIL: $name:$line_no: '$line' exited $got, documented $want"
        sed 's/^/  stderr: /' "$dir/last.err" | tail -n 5
        fail=1
      else
        echo "ok: $name:$line_no: $line (exit $got)"
      fi
      continue
    fi
    if [[ $line =~ ^'<!-- quick: exit '([0-9]+)' -->'$ ]]; then
      want=${BASH_REMATCH[1]}
      continue
    fi
    if [ -n "$want" ]; then
      case $line in
        '```sh') in_block=1 ;;
        *) echo "FAIL: $name:$line_no: a quick marker not followed by a \`\`\`sh block"; fail=1; want="" ;;
      esac
    fi
  done < "$page"
done
[ $ran -gt 0 ] || { echo "FAIL: no quick example found in README.md or docs/"; fail=1; }
[ $fail -eq 0 ] && echo "docs examples: $ran commands exited as documented"
exit $fail
