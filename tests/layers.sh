#!/bin/bash
# The folders include only downward. The layers: common <- geometry, solvers
# <- problems <- trainer <- synth; inside problems/ the systems go gait <-
# linkage <- timing <- cam <- machine (sensing stands apart), inside synth/
# io <- report <- commands. A project include outside a folder's allowed
# set fails, and so does a source folder with no rule or a source file at
# the top of problems/ or synth/ (they hold only their systems' folders).
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
base="common geometry solvers"
declare -A allowed=(
  [common]="common"
  [geometry]="common geometry"
  [solvers]="common solvers"
  [problems/gait]="$base problems/gait"
  [problems/linkage]="$base problems/gait problems/linkage"
  [problems/timing]="$base problems/gait problems/linkage problems/timing"
  [problems/cam]="$base problems/gait problems/linkage problems/timing problems/cam"
  [problems/machine]="$base problems/gait problems/linkage problems/timing problems/cam problems/machine"
  [problems/sensing]="$base problems/sensing"
  [trainer]="$base problems/gait problems/linkage problems/timing problems/cam problems/machine trainer"
  [synth/io]="common synth/io"
  [synth/report]="$base problems/gait problems/linkage problems/timing problems/cam problems/machine trainer synth/io synth/report"
  [synth/commands]="$base problems/gait problems/linkage problems/timing problems/cam problems/machine problems/sensing trainer synth/io synth/report synth/commands"
)
status=0
for top in problems synth; do
  for f in "$root/$top"/*.h "$root/$top"/*.cc; do
    [ -e "$f" ] && { echo "${f#$root/}: a source file at the top of $top/ (it belongs in one of its folders)"; status=1; }
  done
done
while IFS= read -r dir; do
  folder=${dir#$root/}
  [ -n "${allowed[$folder]+set}" ] || { echo "$folder/: a source folder with no include rule in tests/layers.sh"; status=1; }
done < <(find "$root/common" "$root/geometry" "$root/solvers" "$root/problems" "$root/trainer" "$root/synth" \
           \( -name '*.h' -o -name '*.cc' \) -printf '%h\n' | sort -u)
for folder in "${!allowed[@]}"; do
  [ -d "$root/$folder" ] || { echo "missing folder $folder"; status=1; continue; }
  while IFS= read -r line; do
    file=${line%%:*}
    target=${line#*#include \"}
    target=${target%%\"*}
    dep=${target%/*}
    case " ${allowed[$folder]} " in
      *" $dep "*) ;;
      *) echo "${file#$root/}: includes $target (a $folder file may include ${allowed[$folder]})"; status=1 ;;
    esac
  done < <(grep -HE '^#include "[^"]+/[^"]+"' "$root/$folder"/*.h "$root/$folder"/*.cc 2>/dev/null)
done
[ $status -eq 0 ] && echo "layers: every include points downward"
exit $status
