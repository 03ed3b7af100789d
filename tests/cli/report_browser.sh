#!/usr/bin/env bash
# The report pages in headless Chromium: the design's report.html, a
# sweep's, a patients sweep's, the pressure sweep's, the trade-off front's,
# an adjustable machine's and a family's --report pages
# each load with no errors (uncaught or console.error, both shown in the
# page's #errors), render every figure (the design's machine drawing at
# equal scale, animating), show their passes in the rendered table, and
# give a screenshot (argument 2, and the same name with -sweep, -patients,
# -pressure, -tradeoff, -adjustable, -family) for a person to look at.
set -u
synth=$1
shot=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then echo "FAIL: chromium not found (bootstrap test installs Debian's chromium)"; exit 1; fi
flags=(--headless --no-sandbox --disable-gpu --virtual-time-budget=4000)
fail=0
check_page() {  # check_page NAME HTML TABLE_ID PASSES SCREENSHOT HEIGHT MIN_FIGURES
  local name=$1 page="file://$2" table=$3 want=$4 png=$5 height=$6 least=$7 dom="$dir/$1-dom.html"
  timeout 120 "$browser" "${flags[@]}" --dump-dom "$page" > "$dom" 2>> "$dir/browser.log"
  local figures rendered errors passes
  figures=$(grep -o 'class="figure" id="[^"]*"' "$dom" | wc -l)
  rendered=$(grep -o 'class="figure" id="[^"]*" data-rendered="1"' "$dom" | wc -l)
  if [ "$figures" -lt "$least" ] || [ "$rendered" -ne "$figures" ]; then echo "FAIL: $name: $rendered of $figures figures rendered"; fail=1; fi
  grep -q 'data-ready="1"' "$dom" || { echo "FAIL: $name: the page script did not finish"; fail=1; }
  errors=$(sed -n 's/.*<div id="errors">\([^<]*\)<\/div>.*/\1/p' "$dom")
  if [ -n "$errors" ]; then echo "FAIL: $name: page errors: $errors"; fail=1; fi
  # Counted inside the rendered table (the page's script holds the markup too).
  passes=$(grep -o "<table id=\"$table\">.*" "$dom" | sed 's/<\/table>.*//' | grep -o '<span class="pass">[a-z]*</span>' | wc -l)
  [ "$passes" -ge "$want" ] || { echo "FAIL: $name: the $table table shows $passes passes, not $want"; fail=1; }
  timeout 120 "$browser" "${flags[@]}" --window-size=1300,"$height" --screenshot="$png" "$page" 2>> "$dir/browser.log"
  [ -s "$png" ] || { echo "FAIL: $name: no screenshot"; fail=1; }
  echo "$name: $rendered of $figures figures rendered, $passes passes shown; screenshot $png"
}
"$synth" design -q --set linkage.starts=30 --set linkage.refine=2 -o "$dir/design" > /dev/null || { echo "FAIL: synth design"; exit 1; }
check_page "design report" "$dir/design/report.html" checks 13 "$shot" 5400 11
# The machine drawn to scale: a metre as long across as up, and the frames advancing.
machine=$(grep -o '<div class="figure" id="fig-machine"[^>]*>' "$dir/design report-dom.html")
case $machine in
  *'data-equal-scale="1"'*) ;;
  *) echo "FAIL: design report: fig-machine is not drawn to equal scale: $machine"; fail=1 ;;
esac
frame=$(sed -n 's/.*data-frame="\([0-9]*\)".*/\1/p' <<< "$machine")
[ "${frame:-0}" -gt 0 ] || { echo "FAIL: design report: fig-machine does not animate ($machine)"; fail=1; }
echo "design report: fig-machine $machine"
"$synth" sweep heights -q --from 1.37 --to 2.13 --step 0.38 --set linkage.starts=30 --set linkage.refine=2 --jobs 2 \
  --report "$dir/sweep.html" > /dev/null || { echo "FAIL: synth sweep heights --report"; exit 1; }
check_page "sweep report" "$dir/sweep.html" rows 3 "${shot%.png}-sweep.png" 2300 10
# A patients sweep's page: the ids in the table (one of them needs escaping), plotted against height.
printf 'id,thigh_m,shank_m\nbed<2>,0.40,0.42\nbed-5,0.45,0.43\n' > "$dir/patients.csv"
"$synth" sweep patients -q "$dir/patients.csv" --config "$(dirname "$0")/../../data/design-sequential.json" --set linkage.starts=20 \
  --set linkage.refine=1 --jobs 2 --report "$dir/patients.html" > /dev/null || { echo "FAIL: synth sweep patients --report"; exit 1; }
check_page "patients report" "$dir/patients.html" rows 2 "${shot%.png}-patients.png" 2300 10
grep -q '<td class="l">bed&lt;2&gt;</td>' "$dir/patients report-dom.html" || { echo "FAIL: patients report: the id bed<2> is not in the table"; fail=1; }
# The pressure sweep's page, on the design's own timing (its design.json serves as the timing file).
"$synth" sweep pressure -q --timing "$dir/design/design.json" --alpha 48:60:4 --report "$dir/pressure.html" > /dev/null ||
  { echo "FAIL: synth sweep pressure --report"; exit 1; }
check_page "pressure report" "$dir/pressure.html" rows 6 "${shot%.png}-pressure.png" 1500 3
# The trade-off front's page: two cells at 50 deg.
"$synth" tradeoff -q --alpha 50 --size-bounds 0.291/0.086,0.5 --set linkage.starts=30 --set linkage.refine=2 --jobs 2 \
  --report "$dir/tradeoff.html" > /dev/null || { echo "FAIL: synth tradeoff --report"; exit 1; }
check_page "tradeoff report" "$dir/tradeoff.html" cells 1 "${shot%.png}-tradeoff.png" 2000 3
# An adjustable machine over two heights (one pass per height in its settings table, its drawings to
# scale) and a family over the same two (its one size drawn at both ends), on a cheap configuration.
cat > "$dir/cheap.json" <<'JSON'
{"linkage": {"starts": 20, "cam_aware": false}, "timing": {"degree": 24},
 "cam": {"alpha_max_deg": 60, "max_pivot_distance_m": 0.6, "max_base_radius_m": null, "samples": 1800}}
JSON
"$synth" adjustable -q --from 1.74 --to 1.75 --config "$dir/cheap.json" --report "$dir/adjustable.html" > /dev/null ||
  { echo "FAIL: synth adjustable --report"; exit 1; }
check_page "adjustable report" "$dir/adjustable.html" settings 2 "${shot%.png}-adjustable.png" 2400 5
for id in fig-machine-low fig-machine-high; do
  grep -q "<div class=\"figure\" id=\"$id\"[^>]*data-equal-scale=\"1\"" "$dir/adjustable report-dom.html" ||
    { echo "FAIL: adjustable report: $id is not drawn to equal scale"; fail=1; }
done
"$synth" family -q --from 1.74 --to 1.75 --config "$dir/cheap.json" --report "$dir/family.html" > /dev/null ||
  { echo "FAIL: synth family --report"; exit 1; }
check_page "family report" "$dir/family.html" settings-0 1 "${shot%.png}-family.png" 2600 6
for id in fig-machine-0-low fig-machine-0-high; do
  grep -q "<div class=\"figure\" id=\"$id\"[^>]*data-equal-scale=\"1\"" "$dir/family report-dom.html" ||
    { echo "FAIL: family report: $id is not drawn to equal scale"; fail=1; }
done
exit $fail
