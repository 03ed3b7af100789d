#!/usr/bin/env bash
# The README's picture: the machine to scale, as the report draws it.
#   bash scripts/machine_picture.sh [DESIGN_DIR] [PNG]
# DESIGN_DIR holds a design's report.html (default build/design-H1.75, the
# first README command's; made with `build/synth design --height 1.75` when
# missing). The page is opened in headless Chromium with everything but the
# machine section hidden, and the screenshot written to PNG (default
# docs/machine.png).
set -euo pipefail
cd "$(dirname "$0")/.."
design=${1:-build/design-H1.75}
png=${2:-docs/machine.png}
[ -f "$design/report.html" ] || ./build/synth design -q --height 1.75 -o "$design"
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "machine_picture: chromium not found (apt-get install chromium)" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# The machine section is the report's one wide-first grid.
sed 's#</head>#<style>body > *:not(.wide-first) { display: none !important; } body { margin: 8px; }</style></head>#' \
  "$design/report.html" > "$dir/machine.html"
grep -q 'wide-first' "$dir/machine.html" || { echo "machine_picture: no machine section in $design/report.html" >&2; exit 1; }
"$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=4000 \
  --window-size=1300,885 --screenshot="$dir/machine.png" "file://$dir/machine.html" 2> "$dir/browser.log"
[ -s "$dir/machine.png" ] || { echo "machine_picture: no screenshot" >&2; cat "$dir/browser.log" >&2; exit 1; }
mv "$dir/machine.png" "$png"
echo "machine_picture: $png from $design/report.html"
