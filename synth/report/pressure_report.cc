#include "synth/report/pressure_report.h"

#include "synth/report/report_page.h"

namespace synth {
namespace {

const char* kScript = R"JS(
(function () {
  const S = window.SYNTH_SWEEP;
  const { chart, line, axes, table, fmt } = window.SynthReport;
  const rows = S.rows;
  const unit = S.input.length_unit === 'L' ? 'L' : 'm';
  const palette = { cw: ['#1f77b4', '#6baed6', '#08306b'], ccw: ['#d62728', '#fc9272', '#67000d'] };
  // Near the existence bound the cam grows without limit: sizes on a log axis
  // (only positive values; a base radius <= 0 is a cam that cannot be made).
  function logAxes(x, y) {
    const a = axes(x, y);
    a.scales.y.type = 'logarithmic';
    return a;
  }
  function positive(sets) {
    sets.forEach(d => { d.data = d.data.filter(p => p.y > 0); });
    return sets;
  }
  function series(quantities) {
    const out = [];
    ['cw', 'ccw'].forEach(dir => quantities.forEach(([label, key], q) => {
      const pts = rows.filter(r => r.direction === dir && r.feasible && r[key] !== null && r[key] !== undefined)
        .map(r => ({ x: r.alpha_max_deg, y: r[key] }));
      if (pts.length > 0) out.push(line(label + ' (' + dir + ')', pts, palette[dir][q % 3], { pointRadius: 3 }));
    }));
    return out;
  }
  chart('fig-size', { type: 'scatter', data: { datasets: positive(series([['pivot distance', 'pivot_distance_m'],
      ['prime radius', 'prime_radius_m'], ['base radius', 'base_radius_m']])) },
    options: logAxes('alpha_max (deg)', 'length (' + unit + ', log scale)') });
  chart('fig-pressure', { type: 'scatter', data: { datasets: series([['max pressure angle on the fine sampling', 'max_pressure_angle_deg']]).concat(
      [line('alpha_max', [...new Set(rows.map(r => r.alpha_max_deg))].sort((a, b) => a - b).map(a => ({ x: a, y: a })), '#999',
            { borderDash: [4, 3] })]) },
    options: axes('alpha_max (deg)', 'pressure angle (deg)') });
  chart('fig-curvature', { type: 'scatter', data: { datasets: positive(series([['min convex pitch radius of curvature', 'min_convex_curvature_radius_m']])) },
    options: logAxes('alpha_max (deg)', 'radius (' + unit + ', log scale)') });
  const made = rows.filter(r => r.feasible).length;
  table('summary', ['quantity', 'value'], [
    ['rows', rows.length + ' (' + made + ' with a cam)'], ['timing file', S.input.timing_file],
    ['alpha_max (deg)', S.input.alpha], ['follower L (m), roller / L', S.input.follower_length_m + ', ' + S.input.roller_ratio],
    ['objective, profile', S.input.objective + ', ' + S.input.profile], ['synth', S.synth_version]]);
  table('rows', ['direction', 'alpha_max (deg)', 'result', 'pivot distance', 'prime radius', 'base radius', 'min convex rho', 'undercut', 'reason'],
    rows.map(r => [r.direction, fmt(r.alpha_max_deg, 2), r.feasible ? '<span class="pass">cam</span>' : '<span class="fail">none</span>',
                   fmt(r.pivot_distance_m, 4), fmt(r.prime_radius_m, 4), fmt(r.base_radius_m, 4), fmt(r.min_convex_curvature_radius_m, 4),
                   r.feasible ? (r.undercut ? 'yes' : 'no') : '', r.reason || (r.positive_base_radius === false ? 'base radius <= 0: cannot be made' : '')]));
  document.body.setAttribute('data-ready', '1');
})();
)JS";

}  // namespace

std::string pressure_report_html(const nlohmann::json& sweep) {
  std::string h = report_page_start(
      "synth pressure sweep report", "synth: smallest cam against the pressure-angle limit",
      "synth " + sweep.value("synth_version", std::string()) +
          ". Every number here is in the sweep's JSON and CSV tables (dissertation Table 3.6 for this profile).");
  h += "<h2>Summary</h2><table id=\"summary\"></table>\n<h2>Cam against alpha_max</h2><div class=\"grid\">";
  h += report_figure("fig-size", "Cam size");
  h += report_figure("fig-pressure", "Maximum pressure angle");
  h += report_figure("fig-curvature", "Smallest convex pitch radius of curvature (undercut when it reaches the roller)");
  h += "</div>\n<h2>Rows</h2><table id=\"rows\"></table>\n";
  return h + report_page_end({{"SYNTH_SWEEP", &sweep}}, kScript);
}

}  // namespace synth
