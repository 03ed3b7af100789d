#!/usr/bin/env bash
# report.html in headless Chromium: it loads with no errors (uncaught or
# console.error, both shown in the page's #errors), every figure renders
# content, and a screenshot is written (argument 2) for a person to look at.
set -u
synth=$1
shot=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then echo "FAIL: chromium not found (bootstrap test installs Debian's chromium)"; exit 1; fi
"$synth" design -q --set linkage.starts=30 --set linkage.refine=2 -o "$dir/design" > /dev/null || { echo "FAIL: synth design"; exit 1; }
page="file://$dir/design/report.html"
flags=(--headless --no-sandbox --disable-gpu --virtual-time-budget=4000)
timeout 120 "$browser" "${flags[@]}" --dump-dom "$page" > "$dir/dom.html" 2> "$dir/browser.log"
fail=0
figures=$(grep -o 'class="figure" id="[^"]*"' "$dir/dom.html" | wc -l)
rendered=$(grep -o 'class="figure" id="[^"]*" data-rendered="1"' "$dir/dom.html" | wc -l)
if [ "$figures" -lt 10 ] || [ "$rendered" -ne "$figures" ]; then echo "FAIL: $rendered of $figures figures rendered"; fail=1; fi
grep -q 'data-ready="1"' "$dir/dom.html" || { echo "FAIL: the page script did not finish"; fail=1; }
errors=$(sed -n 's/.*<div id="errors">\([^<]*\)<\/div>.*/\1/p' "$dir/dom.html")
if [ -n "$errors" ]; then echo "FAIL: page errors: $errors"; fail=1; fi
# Counted inside the rendered tables (the page's script holds the markup too).
checks=$(grep -o '<table id="checks">.*' "$dir/dom.html" | sed 's/<\/table>.*//' | grep -o '<span class="pass">pass</span>' | wc -l)
[ "$checks" -ge 10 ] || { echo "FAIL: the check table shows $checks passed checks"; fail=1; }
timeout 120 "$browser" "${flags[@]}" --window-size=1300,4600 --screenshot="$shot" "$page" 2>> "$dir/browser.log"
[ -s "$shot" ] || { echo "FAIL: no screenshot"; fail=1; }
[ $fail -eq 0 ] && echo "design report: $rendered figures rendered, no page errors; screenshot $shot"

# The sweep report (synth sweep heights --report), the same way.
sweep_shot=${shot%.png}-sweep.png
"$synth" sweep heights -q --from 1.37 --to 2.13 --step 0.38 --set linkage.starts=30 --set linkage.refine=2 --jobs 2 \
  --report "$dir/sweep.html" > /dev/null || { echo "FAIL: synth sweep heights --report"; exit 1; }
page="file://$dir/sweep.html"
timeout 120 "$browser" "${flags[@]}" --dump-dom "$page" > "$dir/sweep-dom.html" 2>> "$dir/browser.log"
figures=$(grep -o 'class="figure" id="[^"]*"' "$dir/sweep-dom.html" | wc -l)
rendered=$(grep -o 'class="figure" id="[^"]*" data-rendered="1"' "$dir/sweep-dom.html" | wc -l)
if [ "$figures" -lt 10 ] || [ "$rendered" -ne "$figures" ]; then echo "FAIL: sweep report: $rendered of $figures figures rendered"; fail=1; fi
grep -q 'data-ready="1"' "$dir/sweep-dom.html" || { echo "FAIL: the sweep page script did not finish"; fail=1; }
errors=$(sed -n 's/.*<div id="errors">\([^<]*\)<\/div>.*/\1/p' "$dir/sweep-dom.html")
if [ -n "$errors" ]; then echo "FAIL: sweep page errors: $errors"; fail=1; fi
passing=$(grep -o '<table id="rows">.*' "$dir/sweep-dom.html" | sed 's/<\/table>.*//' | grep -o '<span class="pass">pass</span>' | wc -l)
[ "$passing" -eq 3 ] || { echo "FAIL: the sweep table shows $passing passing rows, not 3"; fail=1; }
timeout 120 "$browser" "${flags[@]}" --window-size=1300,2300 --screenshot="$sweep_shot" "$page" 2>> "$dir/browser.log"
[ -s "$sweep_shot" ] || { echo "FAIL: no sweep screenshot"; fail=1; }
[ $fail -eq 0 ] && echo "sweep report: $rendered figures rendered, no page errors; screenshot $sweep_shot"
exit $fail
