#include "synth/report/report_html.h"

#include <string>

#include "synth/report/report_page.h"

namespace synth {

namespace {

const char* kScript = R"JS(
(function () {
  const D = window.SYNTH_DESIGN, F = window.SYNTH_FIGURES;
  const colors = { target: '#d62728', curve: '#1f77b4', matched: '#ff7f0e', timed: '#2ca02c', mean: '#444',
                   band: 'rgba(120,120,120,0.18)', right: '#1f77b4', left: '#d62728', fit: '#9467bd' };
  const { equalBounds, chart, line, dots, axes, table, fmt, machineChart } = window.SynthReport;
  // Path (Fig. 2.21 / 3.1).
  const P = F.path;
  chart('fig-path', { type: 'scatter', data: { datasets: [
      line('coupler curve', P.coupler_curve, colors.curve),
      dots('gait targets (ankle, 2 % steps)', P.targets, colors.target, 3),
      dots('matched coupler points', P.matched, colors.matched, 2),
      dots('ankle at the gait times (cam-driven)', P.cam_timed.filter(p => p), colors.timed, 2)] },
    options: Object.assign({ aspectRatio: 1 }, axes('x (m, forward, hip at 0)', 'y (m)', equalBounds([P.coupler_curve, P.targets]))) });
  // Joints (Fig. 2.22 / 3.51).
  const J = F.joints;
  function jointChart(id, mean, sd, right, left, name) {
    const pts = (arr) => arr.map((v, i) => ({ x: J.percent[i], y: v }));
    const lo = mean.map((m, i) => m - sd[i]), hi = mean.map((m, i) => m + sd[i]);
    chart(id, { type: 'scatter', data: { datasets: [
        line('mean - 1 SD', pts(lo), colors.band, { borderWidth: 0 }),
        line('mean + 1 SD', pts(hi), colors.band, { borderWidth: 0, fill: '-1', backgroundColor: colors.band }),
        line('normative mean', pts(mean), colors.mean, { borderDash: [4, 3] }),
        line('right leg (simulated)', pts(right), colors.right, { pointRadius: 2 }),
        line('left leg (simulated)', pts(left), colors.left, { pointRadius: 2 })] },
      options: axes('gait cycle (%)', name + ' flexion (deg)') });
  }
  jointChart('fig-hip', J.hip_mean, J.hip_sd, J.hip_right, J.hip_left, 'hip');
  jointChart('fig-knee', J.knee_mean, J.knee_sd, J.knee_right, J.knee_left, 'knee');
  // Timing (Fig. 3.4-3.7).
  chart('fig-timing', { type: 'scatter', data: { datasets: [
      dots('timing map (matched crank angles)', F.timing.samples, colors.target, 3),
      line('fitted timing function y(x)', F.timing.fit, colors.fit),
      line('constant crank speed', [{ x: 0, y: 0 }, { x: 360, y: 360 }], '#999', { borderDash: [3, 3] })] },
    options: axes('gait time x (deg of cycle)', 'crank rotation from theta_ref (deg)') });
  // Follower profile (Fig. 3.19 / 3.30).
  chart('fig-follower', { type: 'scatter', data: { datasets: [
      dots('discrete profile (shifted, rotated)', F.follower.samples, colors.target, 3),
      line('refit (section 3.5.3)', F.follower.refit, colors.fit, { borderDash: [4, 3] }),
      line('profile the cam is built on', F.follower.cam_profile, colors.timed)] },
    options: axes('cam angle (deg from the base circle)', 'follower displacement (deg)') });
  // Permissible region (Fig. 3.34 / 3.36).
  const R = F.region;
  const w = R.window;
  chart('fig-region', { type: 'scatter', data: { datasets: [
      line('permissible region', R.polygon, 'rgba(31,119,180,0.6)', { fill: 'shape', backgroundColor: 'rgba(31,119,180,0.15)' }),
      dots('rise envelope', R.rise, '#2ca02c', 1), dots('return envelope', R.return, '#ff7f0e', 1),
      line('roller centre path', R.roller_arc, '#444'),
      dots('chosen cam centre', [R.center], colors.target, 6), dots('follower (crank) pivot', [R.pivot], '#000', 5)] },
    options: Object.assign({ aspectRatio: 1 }, axes('x (m, carrier frame)', 'y (m)', { x: { min: -w, max: w }, y: { min: -w, max: w } })) });
  // Cam (Fig. 3.35 / 3.37).
  const C = F.cam;
  chart('fig-cam', { type: 'scatter', data: { datasets: [
      line('cam profile', C.profile, '#333', { borderWidth: 2 }), line('pitch curve (roller centre)', C.pitch, colors.curve, { borderDash: [4, 3] }),
      line('base circle', C.base, '#2ca02c', { borderWidth: 1 })] },
    options: Object.assign({ aspectRatio: 1 }, axes('x (m, cam frame)', 'y (m)', equalBounds([C.profile, C.pitch]))) });
  chart('fig-pressure', { type: 'scatter', data: { datasets: [
      line('pressure angle', C.pressure_deg, colors.fit),
      line('+alpha_max', [{ x: 0, y: C.alpha_max_deg }, { x: 360, y: C.alpha_max_deg }], colors.target, { borderDash: [4, 3] }),
      line('-alpha_max', [{ x: 0, y: -C.alpha_max_deg }, { x: 360, y: -C.alpha_max_deg }], colors.target, { borderDash: [4, 3] })] },
    options: axes('cam angle (deg)', 'pressure angle (deg)') });
  const clip = Math.max(0.2, 3 * C.prime_m);
  const rhoClip = C.pitch_radius_m.map(p => ({ x: p.x, y: Math.max(-clip, Math.min(clip, p.y)) }));
  chart('fig-curvature', { type: 'scatter', data: { datasets: [
      line('pitch-curve radius of curvature (> 0 convex; clipped to +-' + clip.toFixed(2) + ' m)', rhoClip, colors.curve),
      line('roller radius', [{ x: 0, y: C.roller_m }, { x: 360, y: C.roller_m }], colors.target, { borderDash: [4, 3] })] },
    options: axes('cam angle (deg)', 'radius (m)') });
  // Animation (Fig. 3.50).
  const A = F.animation.frames;
  const all = [];
  A.forEach(f => ['right', 'left'].forEach(s => { if (f[s]) all.push(...f[s].linkage, ...f[s].leg); }));
  const anim = chart('fig-animation', { type: 'scatter', data: { datasets: [
      line('coupler curve', P.coupler_curve, 'rgba(31,119,180,0.35)'),
      line('right linkage', [], colors.right, { pointRadius: 3, borderWidth: 2 }),
      line('right coupler', [], colors.right, { borderWidth: 1 }),
      line('right leg', [], '#111', { pointRadius: 4, borderWidth: 4 }),
      line('left linkage', [], colors.left, { pointRadius: 3, borderWidth: 2 }),
      line('left coupler', [], colors.left, { borderWidth: 1 }),
      line('left leg', [], '#777', { pointRadius: 4, borderWidth: 4 })] },
    options: Object.assign({ aspectRatio: 1 }, axes('x (m)', 'y (m)', equalBounds([all, P.coupler_curve]))) });
  // The whole machine to scale (Fig. 3.39 / 3.50): the same frames, every part placed in C++.
  const showMachine = machineChart('fig-machine', { machine: F.machine, animation: F.animation, coupler_curve: P.coupler_curve,
                                                  hip_window: D.safety ? D.safety.hip_window : null });
  let frame = 0;
  function show() {
    const i = frame % A.length, f = A[i];
    const ds = anim.data.datasets;
    ds[1].data = f.right ? f.right.linkage : []; ds[2].data = f.right ? f.right.coupler : []; ds[3].data = f.right ? f.right.leg : [];
    ds[4].data = f.left ? f.left.linkage : []; ds[5].data = f.left ? f.left.coupler : []; ds[6].data = f.left ? f.left.leg : [];
    const label = (i * F.animation.cycle_percent_per_frame).toFixed(0) + ' % of the cycle';
    document.getElementById('frame-label').textContent = label;
    showMachine(i, label + ' (right leg blue, left red: half a cycle apart)');
    anim.update('none');
    document.getElementById('fig-machine').setAttribute('data-frame', String(frame));
    frame++;
  }
  show();
  setInterval(show, 80);
  document.getElementById('fig-animation').setAttribute('data-rendered', '1');
  const Mj = D.machine;
  table('machine-table', ['quantity', 'value'], [
    ['footprint of one leg\'s machine, w x h (m)', fmt(Mj.width_m, 3) + ' x ' + fmt(Mj.height_m, 3)],
    ['footprint x / y (m, hip frame)', fmt(Mj.footprint_m.x_min, 3) + ' .. ' + fmt(Mj.footprint_m.x_max, 3) + ' / ' +
      fmt(Mj.footprint_m.y_min, 3) + ' .. ' + fmt(Mj.footprint_m.y_max, 3)],
    ['cam largest radius / swept about the crank pivot (m)', fmt(Mj.cam_max_radius_m, 3) + ' / ' + fmt(Mj.cam_swept_radius_m, 3)],
    ['follower arm / roller radius (m)', fmt(D.cam.cam.follower_length_m, 3) + ' / ' + fmt(D.cam.cam.roller_radius_m, 3)],
    ['shaft clearance (m)', fmt(Mj.shaft_clearance_m, 4)],
    ['gears: module (mm), face width (m), placement', fmt(D.cam.gear_train.module_mm, 2) + ', ' + fmt(D.cam.gear_train.face_width_m, 3) + ', ' + D.cam.gear_train.placement],
    ...D.cam.gear_train.gears.map(g => [g.gear + ' gear: teeth, pitch radius (m), centre along / across the carrier line (m)',
      g.teeth + ', ' + fmt(g.pitch_radius_m, 4) + ', ' + fmt(g.from_pivot_m, 4) + ' / ' + fmt(g.across_m, 4)]),
    ['cam play from the least backlash (deg)', fmt(D.cam.gear_train.cam_play_deg, 3)]]);
  // Tables.
  table('checks', ['stage', 'check', 'value', 'bound', 'result'],
        D.checks.map(c => [c.stage, c.check, fmt(c.value, 6), fmt(c.bound, 6), c.pass ? '<span class="pass">pass</span>' : c.enforced ? '<span class="fail">FAIL</span>' : '<span class="warn">not met (reported)</span>']));
  const Lk = D.linkage, Tm = D.timing, Cm = D.cam.cam, Sm = D.cam.simulation;
  table('summary', ['quantity', 'value'], [
    ['patient', D.input.description],
    ['J = sum of distances (m)', fmt(Lk.fit.sum_distance_m, 4)], ['crank / coupler / rocker / frame (m)',
      [Lk.linkage.crank_m, Lk.linkage.coupler_m, Lk.linkage.rocker_m, Lk.linkage.frame_m].map(v => v.toFixed(4)).join(' / ')],
    ['transmission angle (deg)', fmt(Lk.transmission_angle_deg.min, 1) + ' - ' + fmt(Lk.transmission_angle_deg.max, 1)],
    ['timing lag range (deg)', fmt(Lk.timing_lag_range_deg, 2)],
    ['timing degree / hip F / knee F (deg^2)', Tm.timing.degree + ' / ' + fmt(Tm.timing.joints.hip_F_deg2, 1) + ' / ' + fmt(Tm.timing.joints.knee_F_deg2, 1)],
    ['follower amplitude (deg)', fmt(Tm.follower.amplitude_deg, 2)],
    ['gears (cam CW / CCW): Ns/Np', Tm.gears.map(g => g.cam_direction + ' ' + g.ns_over_np).join(', ')],
    ['cam direction, alpha_max (deg)', Cm.direction + ', ' + fmt(Cm.alpha_max_deg, 1)],
    ['pivot distance / prime / base radius (m)', [Cm.pivot_distance_m, Cm.prime_radius_m, Cm.base_radius_m].map(v => v.toFixed(4)).join(' / ')],
    ['max pressure angle (deg)', fmt(Cm.max_pressure_angle_deg, 3)], ['undercut', Cm.undercut ? 'yes' : 'no'],
    ['simulated crank error (deg)', Sm.max_crank_error_deg.toExponential(2)], ['phase shift between legs (%)', fmt(Sm.phase_shift_percent, 2)],
    ['shaft clearance (m)', fmt(Sm.shaft_clearance_m, 4) + (Sm.cam_sweeps_shaft ? ' (the cam sweeps over the input shaft: give it its own plane)' : '')]]);
  // Safety: the leg at every instant, within tolerance, and the hip window.
  const S = D.safety;
  if (S) {
    const leg = Lk.input.leg, full = leg.thigh_m + leg.shank_m, mm = (v) => fmt(1000 * v, 3);
    const curve = S.motion.reach_margin_curve;
    const samples = Lk.targets.map((t, i) => ({ x: 360 * i / Lk.targets.length,
                                                y: 1000 * (full - Math.hypot(t.coupler.x_m, t.coupler.y_m)) }));
    const bound = 1000 * D.checks.find(c => c.check === 'reach_margin_m').bound;
    chart('fig-reach', { type: 'scatter', data: { datasets: [
        line('reach margin at every 0.5 deg of the cycle', curve.x_deg.map((x, i) => ({ x: x, y: 1000 * curve.margin_m[i] })), colors.curve),
        dots('at the gait samples', samples, colors.target, 3),
        line('the margin asked (linkage.reach_margin_m, or the knee margin)', [{ x: 0, y: bound }, { x: 360, y: bound }], colors.matched, { borderDash: [4, 3] }),
        line('full extension', [{ x: 0, y: 0 }, { x: 360, y: 0 }], '#000', { borderWidth: 1 }),
        line('worst machine within tolerance (linearized)', [{ x: 0, y: 1000 * S.tolerance.linearized_worst.reach_margin_m },
          { x: 360, y: 1000 * S.tolerance.linearized_worst.reach_margin_m }], colors.left, { borderDash: [2, 2] })] },
      options: axes('gait time x (deg of cycle)', 'thigh + shank - |hip to ankle| (mm, shown up to 10)',
                    { x: { min: 0, max: 360 }, y: { min: Math.floor(Math.min(0, 1000 * S.tolerance.linearized_worst.reach_margin_m) - 1), max: 10 } }) });
    const W = S.hip_window;
    const ring = W.boundary_m.map(p => ({ x: 1000 * p[0], y: 1000 * p[1] }));
    const box = D.config.tolerance.hip_box_m * 1000;
    const square = (half) => [[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]].map(([u, v]) => ({ x: u * half, y: v * half }));
    chart('fig-window', { type: 'scatter', data: { datasets: [
        line('safe hip window (leg never overstretched, knee within its band)', ring.concat(ring.slice(0, 1)), colors.timed,
             { fill: 'shape', backgroundColor: 'rgba(44,160,44,0.15)' }),
        line('largest centred square inside it', square(1000 * W.box_half_width_m), colors.curve, { borderDash: [4, 3] }),
        line('hip placement asked (tolerance.hip_box_m)', box > 0 ? square(box) : [], colors.target),
        dots('design hip position', [{ x: 0, y: 0 }], '#000', 4)] },
      options: Object.assign({ aspectRatio: 1 }, axes('hip offset forward (mm)', 'hip offset up (mm)', equalBounds([ring]))) });
    const side = (name, s) => [name, mm(s.extent_m) + ' mm', s.bound + (s.bound === 'none' ? '' : ' at x = ' + fmt(s.x_deg, 1) + ' deg')];
    const M = S.motion, T = S.tolerance;
    table('safety-table', ['quantity', 'value', 'where / bound'], [
      ['reach margin over the whole motion', mm(M.reach_margin_m) + ' mm', 'crank ' + fmt(M.farthest_crank_deg, 1) + ' deg (grid bound ' + (1000 * M.grid_bound_m).toExponential(1) + ' mm)'],
      ['least knee flexion', fmt(M.knee_min_deg, 3) + ' deg', ''],
      ['least hip / knee band margin, any instant', fmt(M.hip_band_margin_deg, 3) + ' / ' + fmt(M.knee_band_margin_deg, 3) + ' deg',
        'x = ' + fmt(M.hip_band_x_deg, 1) + ' / ' + fmt(M.knee_band_x_deg, 1) + ' deg'],
      ['transmission angle over the turn', fmt(M.transmission_min_deg, 2) + ' - ' + fmt(M.transmission_max_deg, 2) + ' deg', ''],
      ['tolerance on every drawing dimension', '+- ' + mm(T.length_m) + ' mm', T.machines + ' Monte Carlo machines, seed ' + T.seed],
      ['reach margin: nominal / linearized worst / Monte Carlo least', mm(T.nominal.reach_margin_m) + ' / ' + mm(T.linearized_worst.reach_margin_m) + ' / ' +
        mm(T.monte_carlo.min_reach_margin_m) + ' mm', T.monte_carlo.overreaching + ' of ' + T.machines + ' machines overreach'],
      ['largest path error: nominal / linearized worst / Monte Carlo 95 %', mm(T.nominal.max_path_error_m) + ' / ' + mm(T.linearized_worst.max_path_error_m) + ' / ' +
        mm(T.monte_carlo.p95_path_error_m) + ' mm', ''],
      ['knee band margin: nominal / linearized worst / Monte Carlo least', fmt(T.nominal.knee_band_margin_deg, 2) + ' / ' +
        fmt(T.linearized_worst.knee_band_margin_deg, 2) + ' / ' + fmt(T.monte_carlo.min_knee_band_margin_deg, 2) + ' deg', 'at the gait samples'],
      side('hip window forward', W.forward), side('hip window back', W.back), side('hip window up', W.up), side('hip window down', W.down),
      ['largest centred square in the window', '+- ' + mm(W.box_half_width_m) + ' mm', W.contains_design ? '' : 'the design position itself fails']]);
    table('sensitivity-table', ['drawing dimension', 'largest ankle motion (mm per mm)', 'reach margin (mm per mm, at its least)'],
          T.sensitivity.map(s => [s.dimension, fmt(s.ankle_m_per_m, 3), fmt(s.reach_margin_m_per_m, 3)]));
  }
  // Dynamics: the machine as a drive.
  const Y = D.dynamics;
  if (Y) {
    const c = Y.curves, pct = (i) => c.x_deg[i] / 3.6;
    const series = (v) => v.map((y, i) => ({ x: pct(i), y: y })).filter(p => p.y !== null);
    const byCam = (v, k) => c.cam_deg.map((a, i) => ({ x: a, y: v[i] === null ? null : k * v[i] })).filter(p => p.y !== null).sort((p, q) => p.x - q.x);
    const cycle = { x: { min: 0, max: 100 } };
    chart('fig-torque', { type: 'scatter', data: { datasets: [
        line('crank torque, one leg (on the crank from the timing mechanism, + forward)', series(c.crank_torque_nm), colors.curve),
        line('input shaft torque, both legs (+ the motor drives, - it brakes)', series(c.input_torque_nm), colors.target)] },
      options: axes('gait cycle (%)', 'torque (N m)', cycle) });
    chart('fig-power', { type: 'scatter', data: { datasets: [
        line('input power, both legs (+ the motor drives, - it brakes)', series(c.input_power_w), colors.target),
        line('zero', [{ x: 0, y: 0 }, { x: 100, y: 0 }], '#000', { borderWidth: 1 })] },
      options: axes('gait cycle (%)', 'power (W)', cycle) });
    chart('fig-spring', { type: 'scatter', data: { datasets: [
        line('spring torque (pulls the crank forward)', series(c.spring_torque_nm), colors.timed),
        line('torque the crank needs (the spring must stay above it)', series(c.crank_torque_nm), colors.curve)] },
      options: axes('gait cycle (%)', 'torque (N m)', cycle) });
    chart('fig-contact', { type: 'scatter', data: { datasets: [
        line('cam-roller contact force', byCam(c.contact_force_n, 1), colors.fit)] },
      options: axes('cam angle (deg)', 'force (N)', { x: { min: 0, max: 360 } }) });
    chart('fig-stress', { type: 'scatter', data: { datasets: [
        line('Hertz contact stress (line contact, ' + fmt(1000 * Y.contact.roller_width_m, 0) + ' mm roller)', byCam(c.contact_stress_pa, 1e-6), colors.left)] },
      options: axes('cam angle (deg)', 'stress (MPa)', { x: { min: 0, max: 360 } }) });
    const ex = (e, unit, d) => fmt(e.min, d) + ' to ' + fmt(e.max, d) + ' ' + unit + ' (RMS ' + fmt(e.rms, d) + ')';
    const sp = Y.spring, ct = Y.contact;
    table('dynamics-table', ['quantity', 'value'], [
      ['patient mass, cycle time, body weight on the plate in stance', fmt(Y.patient_mass_kg, 1) + ' kg, ' + fmt(Y.cycle_time_s, 2) + ' s, ' + fmt(100 * Y.stance_weight_share, 0) + ' %'],
      ['crank torque, one leg', ex(Y.crank_torque_nm, 'N m', 2)],
      ['input torque, both legs', ex(Y.input_torque_nm, 'N m', 2)],
      ['input power, both legs', ex(Y.input_power_w, 'W', 1)],
      ['torsion spring: preload, rate', fmt(sp.preload_nm, 2) + ' N m, ' + fmt(sp.rate_nm_per_rad, 2) + ' N m/rad (wound ' + fmt(sp.prewind_deg, 0) + ' deg, x ' + fmt(sp.safety_factor, 2) + ')'],
      ['least spring margin', fmt(sp.min_margin_nm, 2) + ' N m at x = ' + fmt(sp.min_margin_x_deg, 1) + ' deg'],
      ['largest contact force / Hertz stress', fmt(ct.max_force_n, 1) + ' N / ' + (ct.max_stress_pa === null ? 'infinite' : fmt(ct.max_stress_pa / 1e6, 1) + ' MPa')],
      ...Y.pins.map(p => ['largest load, pin ' + p.pin, fmt(p.max_load_n, 1) + ' N at x = ' + fmt(p.max_x_deg, 1) + ' deg']),
      ['Newton-Euler against the power balance', Y.formulation_difference.toExponential(1) + ' of the peak power']]);
  }
  const rows = Tm.timing.degree_table.map(r => [r.degree, fmt(r.objective_deg2, 2), fmt(r.hip_F_deg2, 1), fmt(r.knee_F_deg2, 1), r.ik_failures]);
  table('degree-table', ['degree', 'F (deg^2)', 'hip F', 'knee F', 'IK failures'], rows);
  document.body.setAttribute('data-ready', '1');
})();
)JS";

}  // namespace

std::string report_html(const nlohmann::json& design, const nlohmann::json& figures) {
  std::string h = report_page_start("synth design report", "synth: gait trainer design",
                                    "synth " + design.value("synth_version", std::string()) +
                                        ". Every number here is in design.json next to this page; the configuration "
                                        "there reproduces it.");
  h += "<h2>Summary and checks</h2><div class=\"grid\"><table id=\"summary\"></table><table id=\"checks\"></table></div>\n";
  auto fig = [&](const char* id, const char* title) { h += report_figure(id, title); };
  h += "<h2>Linkage and legs</h2><div class=\"grid\">";
  fig("fig-path", "Ankle path, coupler curve and timing (Fig. 2.21 / 3.1)");
  fig("fig-animation", "Both legs through one cycle, driven by the simulated cam (Fig. 3.50)");
  fig("fig-hip", "Hip against the normative mean and 1 SD (Fig. 2.22 / 3.51)");
  fig("fig-knee", "Knee against the normative mean and 1 SD (Fig. 2.22 / 3.51)");
  h += "</div><p id=\"frame-label\"></p>\n";
  h += "<h2>The machine to scale</h2><div class=\"grid wide-first\">";
  fig("fig-machine", "The whole machine through one cycle, 1 m the same length across and up (Fig. 3.39 / 3.50)");
  h += "<div><table id=\"machine-table\"></table><p>Both legs' mechanisms in one side view (they turn in parallel "
       "planes), the right half a cycle ahead of the left. The carrier turns about the crank pivot with the input "
       "shaft and carries the cam, on the planet gear; the fixed sun gear sits on the shaft. The cam turns once per "
       "cycle about its centre relative to the carrier (the line from its centre marks its zero angle): with the "
       "carrier it turns twice as fast, or keeps its orientation (Table 3.4). The roller rides on the follower arm, "
       "which is the crank itself. The dashed box is design.json's machine footprint; the green patch at the hip is "
       "the safe hip window, magnified as its legend says (the Safety section draws it in mm).</p></div></div>\n";
  if (design.contains("safety")) {
    h += "<h2>Safety: every instant, every machine within tolerance, where the hip may sit</h2><div class=\"grid\">";
    fig("fig-reach", "How far inside full extension the ankle stays, over the whole cycle");
    fig("fig-window", "Safe hip window about the design hip position (mm)");
    h += "</div><div class=\"grid\"><table id=\"safety-table\"></table><table id=\"sensitivity-table\"></table></div>\n";
  }
  if (design.contains("dynamics")) {
    h += "<h2>Dynamics: the machine as a drive</h2><div class=\"grid\">";
    fig("fig-torque", "Crank torque (one leg) and input shaft torque (both legs)");
    fig("fig-power", "Input power (both legs)");
    fig("fig-spring", "The cam's spring against the torque the crank needs");
    fig("fig-contact", "Cam-roller contact force");
    fig("fig-stress", "Cam-roller contact stress");
    h += "<table id=\"dynamics-table\"></table></div>\n";
  }
  h += "<h2>Timing</h2><div class=\"grid\">";
  fig("fig-timing", "Timing function (Fig. 3.4 - 3.7)");
  fig("fig-follower", "Follower displacement profile, raw and fitted (Fig. 3.19 / 3.30)");
  h += "</div><h3>Degree table (Tables 3.1 - 3.3)</h3><table id=\"degree-table\"></table>\n";
  h += "<h2>Cam</h2><div class=\"grid\">";
  fig("fig-region", "Permissible region, envelopes and the chosen centre (Fig. 3.34 / 3.36)");
  fig("fig-cam", "Cam profile, pitch curve and base circle (Fig. 3.35 / 3.37)");
  fig("fig-pressure", "Pressure angle");
  fig("fig-curvature", "Pitch-curve radius of curvature");
  h += "</div>\n";
  return h + report_page_end({{"SYNTH_DESIGN", &design}, {"SYNTH_FIGURES", &figures}}, kScript);
}

}  // namespace synth
