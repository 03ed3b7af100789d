#include "synth/report/adjustable_report.h"

#include <cstdio>

#include "synth/report/report_page.h"

namespace synth {
namespace {

using nlohmann::json;

// What both pages draw from a list of machines (one for synth adjustable,
// one per size for synth family), each {label, heights, machine}.
const char* kCommon = R"JS(
window.SynthRange = (function () {
  const { chart, line, dots, axes, table, fmt } = window.SynthReport;
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f', '#bcbd22'];
  const esc = t => String(t).replace(/[&<>"']/g, c => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
  const H = 'patient height H (m)';
  const names = { pivot_x_m: 'hip to crank pivot x (m)', pivot_y_m: 'hip to crank pivot y (m)', crank_m: 'crank (m)',
                  coupler_m: 'coupler (m)', rocker_m: 'rocker (m)', frame_m: 'frame (m)', frame_angle_deg: 'frame angle (deg)',
                  point_distance_m: 'coupler point distance (m)', point_angle_deg: 'coupler point angle (deg)' };
  const label = k => names[k] || k;
  const settingKeys = hs => hs.length ? Object.keys(hs[0].settings) : [];
  const pts = (hs, v) => hs.map(h => ({ x: h.height_m, y: v(h) }));
  const span = ms => [Math.min(...ms.map(m => m.heights[0].height_m)), Math.max(...ms.map(m => m.heights[m.heights.length - 1].height_m))];
  // J / H of every machine, and the per-height optimum across the range.
  function fit(id, ms, optimum) {
    const [lo, hi] = span(ms);
    const sets = ms.map((m, i) => line(m.label, pts(m.heights, h => h.J_over_H), palette[i % palette.length], { pointRadius: 3 }));
    sets.push(line('per-height optimum (the design at ' + optimum.height_m.toFixed(2) + ' m, the same J / H at every height)',
                   [{ x: lo, y: optimum.J_over_H }, { x: hi, y: optimum.J_over_H }], '#444', { borderDash: [5, 4] }));
    chart(id, { type: 'scatter', data: { datasets: sets }, options: axes(H, 'J / H (path fit over height, dimensionless)') });
  }
  // The least distance of the hip and the knee inside their +-1 SD bands (below 0: outside).
  function margins(id, ms) {
    const [lo, hi] = span(ms);
    const sets = [];
    ms.forEach((m, i) => {
      const c = palette[i % palette.length], tag = ms.length > 1 ? ' (' + m.label + ')' : '';
      sets.push(line('hip' + tag, pts(m.heights, h => h.hip_band_margin_deg), c, { pointRadius: 3 }));
      sets.push(line('knee' + tag, pts(m.heights, h => h.knee_band_margin_deg), c, { pointRadius: 3, pointStyle: 'rect', borderDash: [4, 3] }));
    });
    sets.push(line('band edge (0)', [{ x: lo, y: 0 }, { x: hi, y: 0 }], '#b00020', { borderWidth: 1 }));
    chart(id, { type: 'scatter', data: { datasets: sets }, options: axes(H, 'margin inside the 1 SD band (deg)') });
  }
  // Each setting against height, as its change from the lowest height's
  // (a few mm over a range: on its own scale it would look flat); lengths
  // in mm on the left axis, angles in deg on the right.
  function settings(id, ms) {
    const sets = [];
    let c = 0, angles = false;
    ms.forEach(m => settingKeys(m.heights).forEach(k => {
      const deg = k.endsWith('_deg'), h0 = m.heights[0], v0 = h0.settings[k];
      angles = angles || deg;
      const name = label(k).replace(/ \((m|deg)\)$/, '') + ' (' + fmt(v0, deg ? 2 : 4) + (deg ? ' deg' : ' m') + ' at ' + h0.height_m.toFixed(2) + ' m)';
      sets.push(line(name, pts(m.heights, h => (h.settings[k] - v0) * (deg ? 1 : 1000)), palette[c++ % palette.length],
                     { pointRadius: 3, yAxisID: deg ? 'y1' : 'y' }));
    }));
    const options = axes(H, 'change of a length setting (mm)');
    if (angles) options.scales.y1 = { position: 'right', title: { display: true, text: 'change of an angle setting (deg)' }, grid: { drawOnChartArea: false } };
    chart(id, { type: 'scatter', data: { datasets: sets }, options: options });
  }
  // Height -> settings, J / H, margins, result.
  function settingsTable(id, m) {
    const keys = settingKeys(m.heights);
    table(id, ['H (m)'].concat(keys.map(label), ['J / H', 'hip margin (deg)', 'knee margin (deg)', 'result']),
      m.heights.map(h => [fmt(h.height_m, 2)].concat(keys.map(k => fmt(h.settings[k], k.endsWith('_deg') ? 2 : 4)),
        [fmt(h.J_over_H, 5), fmt(h.hip_band_margin_deg, 2), fmt(h.knee_band_margin_deg, 2),
         h.passed ? '<span class="pass">pass</span>' : '<span class="fail">FAIL</span>'])));
  }
  // Every check missed at every height (or the first failure, when the exact stages did not run).
  function failures(id, ms) {
    const rows = [];
    ms.forEach(m => m.heights.forEach(h => {
      const missed = (h.checks || []).filter(c => !c.pass && c.enforced);
      missed.forEach(c => rows.push([fmt(h.height_m, 2), c.stage, c.check, fmt(c.value, 6), fmt(c.bound, 6)]));
      if (!h.passed && missed.length === 0) rows.push([fmt(h.height_m, 2), '', esc(h.failure), '', '']);
    }));
    if (rows.length === 0) rows.push(['none', 'every check passed at every height', '', '', '']);
    table(id, ['H (m)', 'stage', 'check', 'value', 'bound'], rows);
  }
  // The machine at the lowest and highest height of hs, to scale, in the figures idLow and idHigh.
  function drawEnds(idLow, idHigh, hs) {
    [[idLow, hs[0]], [idHigh, hs[hs.length - 1]]].forEach(([id, h]) => {
      const box = document.getElementById(id);
      if (!h.drawing) {
        box.setAttribute('data-rendered', '1');
        box.insertAdjacentHTML('beforeend', '<p>Not drawn: this height did not pass (' + esc(h.failure) + ').</p>');
        return;
      }
      window.SynthReport.machineChart(id, h.drawing)(0, 'H = ' + h.height_m.toFixed(2) + ' m, at the start of the gait cycle (right leg blue, left red)');
    });
  }
  return { palette: palette, esc: esc, fit: fit, margins: margins, settings: settings, settingsTable: settingsTable, failures: failures,
           drawEnds: drawEnds };
})();
)JS";

const char* kAdjustable = R"JS(
(function () {
  const D = window.SYNTH_ADJUSTABLE;
  const { table, fmt } = window.SynthReport;
  const R = window.SynthRange;
  const M = D.machine, hs = D.heights;
  const ms = [{ label: 'this machine (' + M.adjust + ' set per height)', heights: hs }];
  R.fit('fig-fit', ms, D.per_height_optimum);
  R.margins('fig-margins', ms);
  R.settings('fig-settings', ms);
  R.settingsTable('settings', ms[0]);
  R.failures('failures', ms);
  const passed = hs.filter(h => h.passed).length;
  table('summary', ['quantity', 'value'], [
    ['heights (m)', D.range.from_m + ' to ' + D.range.to_m + ' step ' + D.range.step_m + ' (' + hs.length + ')'],
    ['set per height', M.adjust], ['designed at (m)', fmt(M.start_height_m, 2)],
    ['result', (D.passed ? '<span class="pass">pass</span>' : '<span class="fail">FAIL</span>') + ' ' + passed + ' of ' + hs.length + ' heights'],
    ['worst J / H', fmt(D.worst_J_over_H, 5)], ['per-height optimum J / H', fmt(D.per_height_optimum.J_over_H, 5)],
    ['cam: pivot distance / base radius (m)', fmt(M.cam.pivot_distance_m, 4) + ' / ' + fmt(M.cam.base_radius_m, 4)],
    ['cam: direction, max pressure angle (deg)', M.cam.direction + ', ' + fmt(M.cam.max_pressure_angle_deg, 2)]]
    .concat(Object.keys(M.shared).map(k => ['shared: ' + k, fmt(M.shared[k], 4)])));
  R.drawEnds('fig-machine-low', 'fig-machine-high', hs);
  document.body.setAttribute('data-ready', '1');
})();
)JS";

const char* kFamily = R"JS(
(function () {
  const D = window.SYNTH_FAMILY;
  const { chart, line, axes, table, fmt } = window.SynthReport;
  const R = window.SynthRange;
  const ms = D.sizes.map((s, i) => ({ label: 'size ' + (i + 1) + ' (' + s.from_m.toFixed(2) + '-' + s.to_m.toFixed(2) + ' m)', heights: s.heights }));
  // The sizes as intervals on the height axis, one row each.
  chart('fig-sizes', { type: 'scatter', data: { datasets: D.sizes.map((s, i) =>
      line(ms[i].label, [{ x: s.from_m, y: i + 1 }, { x: s.to_m, y: i + 1 }], R.palette[i % R.palette.length], { borderWidth: 8, pointRadius: 5 })) },
    options: (() => { const o = axes('patient height H (m)', 'size');
      Object.assign(o.scales.x, { min: D.range.from_m - 0.02, max: D.range.to_m + 0.02 });
      Object.assign(o.scales.y, { min: 0, max: D.sizes.length + 1,
        ticks: { stepSize: 1, callback: v => v >= 1 && v <= D.sizes.length ? v : '' } }); return o; })() });
  R.fit('fig-fit', ms, D.per_height_optimum);
  R.margins('fig-margins', ms);
  R.settings('fig-settings', ms);
  R.failures('failures', ms);
  ms.forEach((m, i) => R.settingsTable('settings-' + i, m));
  if (D.drawn) D.sizes.forEach((s, i) => R.drawEnds('fig-machine-' + i + '-low', 'fig-machine-' + i + '-high', s.heights));
  table('summary', ['quantity', 'value'], [
    ['heights (m)', D.range.from_m + ' to ' + D.range.to_m + ' at 1 cm steps'], ['set per height', D.adjust],
    ['sizes', String(D.size_count)], ['machines tried', String(D.machines_tried)],
    ['per-height optimum J / H (the design at ' + fmt(D.per_height_optimum.height_m, 2) + ' m)', fmt(D.per_height_optimum.J_over_H, 5)]]
    .concat(D.sizes.map((s, i) => [ms[i].label, 'worst J / H ' + fmt(s.worst_J_over_H, 5) + ', ' +
      (s.passed ? '<span class="pass">pass</span>' : '<span class="fail">FAIL</span>')])));
  document.body.setAttribute('data-ready', '1');
})();
)JS";

const char* kOptimumNote =
    "The per-height optimum is the design made at one height: its synthesized shape, and hence its J / H, are the "
    "same at every height for a given leg proportion (every length scales with the patient), so a machine designed "
    "for each height alone would reach that J / H at each.";

std::string range_figures(std::string h) {
  h += "<div class=\"grid\">";
  h += report_figure("fig-fit", "J / H against height, beside the per-height optimum");
  h += report_figure("fig-margins", "Hip and knee: least margin inside the 1 SD band");
  h += report_figure("fig-settings", "The settings against height, as changes from the lowest height's (the table has the values)");
  return h;
}

}  // namespace

std::string adjustable_report_html(const json& doc) {
  const json& m = doc.at("machine");
  std::string h = report_page_start(
      "synth adjustable report", "synth: one adjustable machine",
      "synth " + doc.value("synth_version", std::string()) + ". One machine and one cam with the " +
          m.value("adjust", std::string()) + " setting chosen per height. Every number here is in the document of "
          "synth adjustable -o; its configuration reproduces it. " + kOptimumNote);
  h += "<h2>Summary</h2><table id=\"summary\"></table>\n<h2>Over the range</h2>";
  h = range_figures(h);
  h += "<div></div></div>\n<h2>Settings table</h2><p>The machine is set by this table: for each patient height, the "
       "settings, and what the machine then reaches.</p><table id=\"settings\"></table>\n";
  h += "<h2>The machine at its lowest and highest setting</h2><div class=\"grid\">";
  h += report_figure("fig-machine-low", "At the lowest height, to scale (1 m as long across as up)");
  h += report_figure("fig-machine-high", "At the highest height, to scale (1 m as long across as up)");
  h += "</div>\n<h2>Failed checks</h2><table id=\"failures\"></table>\n";
  return h + report_page_end({{"SYNTH_ADJUSTABLE", &doc}}, (std::string(kCommon) + kAdjustable).c_str());
}

std::string family_report_html(const json& doc) {
  std::string h = report_page_start(
      "synth family report", "synth: a family of machine sizes",
      "synth " + doc.value("synth_version", std::string()) + ". The fewest sizes that serve every height of the range "
          "at 1 cm steps, each one machine and one cam with the " + doc.value("adjust", std::string()) +
          " setting chosen per height. Every number here is in the document of synth family -o. " + kOptimumNote);
  h += "<h2>Summary</h2><table id=\"summary\"></table>\n<h2>Over the range</h2>";
  h = range_figures(h);
  h += report_figure("fig-sizes", "The sizes' height intervals");
  h += "</div>\n<h2>Settings tables</h2>";
  const json& sizes = doc.at("sizes");
  for (size_t i = 0; i < sizes.size(); ++i) {
    char title[96];
    std::snprintf(title, sizeof title, "size %zu: %.2f-%.2f m", i + 1, sizes[i].value("from_m", 0.0), sizes[i].value("to_m", 0.0));
    h += std::string("<details") + (i == 0 ? " open" : "") + "><summary>" + title + "</summary><table id=\"settings-" +
         std::to_string(i) + "\"></table></details>\n";
  }
  h += "<h2>Each size at its lowest and highest setting</h2>";
  if (!doc.value("drawn", false)) {
    h += "<p>Not drawn: the family has more sizes than a product line would (see docs/adjustable.md).</p>\n";
    h += "<h2>Failed checks</h2><table id=\"failures\"></table>\n";
    return h + report_page_end({{"SYNTH_FAMILY", &doc}}, (std::string(kCommon) + kFamily).c_str());
  }
  h += "<div class=\"grid\">";
  for (size_t i = 0; i < sizes.size(); ++i) {
    const json& hs = sizes[i].at("heights");
    for (const auto& [end, at] : {std::pair{"low", &hs.front()}, std::pair{"high", &hs.back()}}) {
      char caption[96];
      std::snprintf(caption, sizeof caption, "Size %zu at %.2f m, to scale (1 m as long across as up)", i + 1, at->value("height_m", 0.0));
      h += report_figure("fig-machine-" + std::to_string(i) + "-" + end, caption);
    }
  }
  h += "</div>\n<h2>Failed checks</h2><table id=\"failures\"></table>\n";
  return h + report_page_end({{"SYNTH_FAMILY", &doc}}, (std::string(kCommon) + kFamily).c_str());
}

}  // namespace synth
