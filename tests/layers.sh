#!/bin/bash
# The layers include only downward: common <- geometry, solvers <- problems
# <- trainer <- synth. A project include outside a layer's allowed set fails.
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
declare -A allowed=(
  [common]="common"
  [geometry]="common geometry"
  [solvers]="common solvers"
  [problems]="common geometry solvers problems"
  [trainer]="common geometry solvers problems trainer"
)
status=0
for layer in "${!allowed[@]}"; do
  [ -d "$root/$layer" ] || { echo "missing layer folder $layer"; status=1; continue; }
  while IFS= read -r line; do
    file=${line%%:*}
    dep=$(sed -E 's/.*#include "([^/"]+)\/.*/\1/' <<<"$line")
    case " ${allowed[$layer]} " in
      *" $dep "*) ;;
      *) echo "${file#$root/}: includes $dep/ (a $layer file may include ${allowed[$layer]})"; status=1 ;;
    esac
  done < <(grep -HE '^#include "[^/"]+/' "$root/$layer"/*.h "$root/$layer"/*.cc 2>/dev/null)
done
[ $status -eq 0 ] && echo "layers: every include points downward"
exit $status
