#include "synth/report/report_page.h"

namespace synth {
namespace report {
extern const unsigned char kChartJs[];
extern const std::size_t kChartJsSize;
}  // namespace report

namespace {

// JSON inside a <script> element: "</" would end the element.
std::string script_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

const char* kStyle = R"CSS(
body { font-family: system-ui, sans-serif; margin: 24px; color: #222; max-width: 1280px; }
h1 { font-size: 22px; } h2 { font-size: 17px; margin-top: 28px; }
.grid { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 18px; }
.grid.wide-first { grid-template-columns: minmax(0, 2fr) minmax(0, 1fr); }
.figure { border: 1px solid #ddd; border-radius: 6px; padding: 10px; }
.figure h3 { font-size: 14px; margin: 0 0 6px 0; }
.figure p { font-size: 12px; color: #555; margin: 4px 0 0 0; }
table { border-collapse: collapse; font-size: 13px; }
td, th { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th { background: #f3f3f3; } td.l, th.l { text-align: left; }
.pass { color: #176b27; font-weight: 600; } .fail { color: #b00020; font-weight: 600; } .warn { color: #8a5a00; font-weight: 600; }
#errors { color: #b00020; white-space: pre-wrap; }
)CSS";

// Shared by every page: charts that mark their box as rendered (the
// browser test looks for it), datasets, axes and tables.
const char* kHelpers = R"JS(
window.SynthReport = (function () {
  function equalBounds(sets, pad) {
    let xs = [], ys = [];
    sets.forEach(s => s.forEach(p => { if (p) { xs.push(p.x); ys.push(p.y); } }));
    const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    const half = Math.max(x1 - x0, y1 - y0) / 2 * (1 + (pad || 0.08)), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    return { x: { min: cx - half, max: cx + half }, y: { min: cy - half, max: cy + half } };
  }
  // Widen one axis of a chart whose box must show `view` so that a unit is
  // as long across as up; marks the box with data-equal-scale when it holds.
  function equalScale(c, view, id) {
    const fit = () => {
      for (let pass = 0; pass < 3; pass++) {
        const a = c.chartArea, w = a.right - a.left, h = a.bottom - a.top;
        const per = Math.max((view.x_max - view.x_min) / w, (view.y_max - view.y_min) / h);
        const cx = (view.x_min + view.x_max) / 2, cy = (view.y_min + view.y_max) / 2;
        Object.assign(c.options.scales.x, { min: cx - per * w / 2, max: cx + per * w / 2 });
        Object.assign(c.options.scales.y, { min: cy - per * h / 2, max: cy + per * h / 2 });
        c.options.scales.x.ticks = { includeBounds: false };
        c.options.scales.y.ticks = { includeBounds: false };
        c.update('none');
      }
      const sx = c.scales.x, sy = c.scales.y;
      const ratio = Math.abs(sx.getPixelForValue(1) - sx.getPixelForValue(0)) / Math.abs(sy.getPixelForValue(1) - sy.getPixelForValue(0));
      document.getElementById(id).setAttribute('data-equal-scale', Math.abs(ratio - 1) < 0.005 ? '1' : 'no: ' + ratio.toFixed(4));
    };
    fit();
    c.options.onResize = () => setTimeout(fit, 0);
  }
  function chart(id, config) {
    const box = document.getElementById(id);
    const canvas = document.createElement('canvas');
    box.appendChild(canvas);
    config.options = Object.assign({ animation: false, responsive: true, maintainAspectRatio: true }, config.options || {});
    const c = new Chart(canvas, config);
    const points = c.data.datasets.reduce((n, d) => n + (d.data ? d.data.length : 0), 0);
    if (points > 0) box.setAttribute('data-rendered', '1');
    return c;
  }
  function line(label, data, color, extra) {
    return Object.assign({ label: label, data: data, borderColor: color, backgroundColor: color, showLine: true,
                           pointRadius: 0, borderWidth: 1.5 }, extra || {});
  }
  function dots(label, data, color, r) {
    return { label: label, data: data, borderColor: color, backgroundColor: color, showLine: false, pointRadius: r || 3 };
  }
  function axes(xTitle, yTitle, bounds) {
    const s = { x: { type: 'linear', title: { display: true, text: xTitle } }, y: { title: { display: true, text: yTitle } } };
    if (bounds) { Object.assign(s.x, bounds.x); Object.assign(s.y, bounds.y); }
    return { scales: s };
  }
  function table(id, head, rows) {
    const t = document.getElementById(id);
    t.innerHTML = '<tr>' + head.map(h => '<th>' + h + '</th>').join('') + '</tr>' +
      rows.map(r => '<tr>' + r.map((c, i) => '<td' + (i === 0 ? ' class="l"' : '') + '>' + c + '</td>').join('') + '</tr>').join('');
  }
  // The whole machine to scale, from machine_drawing() (machine, animation,
  // coupler_curve; hip_window, design.json's safety.hip_window, if given):
  // returns show(frame, title), which draws one frame. The window is drawn
  // about the hip, magnified by a power of ten to about 2 cm across.
  function hipWindow(W) {
    const far = Math.max(...W.boundary_m.map(p => Math.hypot(p[0], p[1])));
    if (!(far > 0)) return { label: 'safe hip window', points: [] };
    const k = Math.pow(10, Math.max(0, Math.ceil(Math.log10(0.02 / far))));
    const ring = W.boundary_m.map(p => ({ x: k * p[0], y: k * p[1] }));
    return { label: 'safe hip window about the hip' + (k > 1 ? ', magnified ' + k + 'x' : ''), points: ring.concat(ring.slice(0, 1)) };
  }
  function machineChart(id, D) {
    const M = D.machine, A = D.animation.frames, colors = { right: '#1f77b4', left: '#d62728' };
    const side = (name, c, fill) => [
      line(name + ' cam', [], c, { borderWidth: 2, fill: 'shape', backgroundColor: fill }),
      line(name + ' cam mark (its zero angle)', [], c, { borderWidth: 1 }),
      line(name + ' gear pitch circles', [], c, { borderWidth: 1, borderDash: [3, 3], spanGaps: false }),
      line(name + ' carrier', [], c, { borderWidth: 5, pointRadius: 3 }),
      line(name + ' follower arm', [], '#555', { borderWidth: 3 }),
      line(name + ' roller', [], '#555', { borderWidth: 1.5, fill: 'shape', backgroundColor: 'rgba(80,80,80,0.35)' }),
      line(name + ' linkage', [], c, { pointRadius: 3, borderWidth: 2 }),
      line(name + ' coupler', [], c, { borderWidth: 1 }),
      line(name + ' leg', [], name === 'right' ? '#111' : '#777', { pointRadius: 4, borderWidth: 4 })];
    const machine = chart(id, { type: 'scatter', data: { datasets: [
        line('footprint of one leg\'s machine', M.footprint, '#999', { borderDash: [6, 4], borderWidth: 1 }),
        line('coupler curve', D.coupler_curve, 'rgba(31,119,180,0.35)'),
        line('input shaft', M.shaft, '#000', { fill: 'shape', backgroundColor: '#000' }),
        ...side('right', colors.right, 'rgba(31,119,180,0.12)'), ...side('left', colors.left, 'rgba(214,39,40,0.12)'),
        ...(D.hip_window ? [(w => line(w.label, w.points, '#2ca02c', { borderWidth: 2, fill: 'shape', backgroundColor: 'rgba(44,160,44,0.25)' }))(hipWindow(D.hip_window))] : [])] },
      options: Object.assign({ aspectRatio: 1, plugins: { title: { display: true, text: ' ' }, legend: { labels: { boxWidth: 12, font: { size: 10 },
        filter: (item) => !item.text.startsWith('left') } } } },
        axes('x (m, forward, hip at 0)', 'y (m)', { x: { min: M.view.x_min, max: M.view.x_max }, y: { min: M.view.y_min, max: M.view.y_max } })) });
    equalScale(machine, M.view, id);
    return function show(i, title) {
      const m = M.frames[i], f = A[i];
      ['right', 'left'].forEach((s, j) => {
        const md = machine.data.datasets.slice(3 + 9 * j, 12 + 9 * j), ms = m[s], ls = f[s] || { linkage: [], coupler: [], leg: [] };
        [ms.cam, ms.cam_mark, ms.gears, ms.carrier, ms.arm, ms.roller, ls.linkage, ls.coupler, ls.leg].forEach((d, n) => { md[n].data = d; });
      });
      machine.options.plugins.title.text = title;
      machine.update('none');
    };
  }
  const fmt = (v, d) => (v === null || v === undefined) ? '-' : (typeof v === 'number' ? v.toFixed(d === undefined ? 3 : d) : v);
  return { equalBounds: equalBounds, equalScale: equalScale, chart: chart, line: line, dots: dots, axes: axes, table: table, fmt: fmt,
           machineChart: machineChart };
})();
)JS";

std::string report_page_helpers() { return std::string("<script>") + kHelpers + "</script>\n"; }

std::string report_page_head(const std::string& title) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + title + "</title><style>";
  h += kStyle;
  // Uncaught errors and console.error calls are shown on the page (and found by the browser test).
  h += "</style>\n<script>window.SYNTH_ERRORS = [];\nfunction synthShowErrors() { var el = document.getElementById('errors');"
       " if (el) el.textContent = window.SYNTH_ERRORS.map(function (m) { return 'error: ' + m; }).join('\\n'); }\n"
       "function synthError(m) { window.SYNTH_ERRORS.push(String(m)); synthShowErrors(); }\n"
       "window.addEventListener('DOMContentLoaded', synthShowErrors);\n"
       "window.addEventListener('error', function (e) { synthError(e.message); });\n"
       "(function () { var original = console.error; console.error = function () {"
       " synthError(Array.prototype.join.call(arguments, ' ')); original.apply(console, arguments); }; })();</script>\n";
  h += "<script>/* Chart.js, MIT License, bundled at build time */\n";
  h.append(reinterpret_cast<const char*>(report::kChartJs), report::kChartJsSize);
  h += "\n</script>\n";
  h += report_page_helpers();
  h += "</head><body>\n";
  return h;
}

}  // namespace

std::string report_page_start(const std::string& title, const std::string& heading, const std::string& intro) {
  return report_page_head(title) + "<h1>" + heading + "</h1>\n<div id=\"errors\"></div>\n<p>" + intro + "</p>\n";
}

std::string report_figure(const std::string& id, const std::string& title) {
  return "<div class=\"figure\" id=\"" + id + "\"><h3>" + title + "</h3></div>";
}

std::string report_page_end(std::initializer_list<std::pair<const char*, const nlohmann::json*>> data, const char* script) {
  std::string h = "<script>";
  for (const auto& [name, json] : data) h += std::string("window.") + name + " = " + script_safe(json->dump()) + ";\n";
  return h + "</script>\n<script>" + script + "</script>\n</body></html>\n";
}

}  // namespace synth
