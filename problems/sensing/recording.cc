#include "problems/sensing/recording.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/sensing/pedalling_motion.h"

namespace synth::problems {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

RecordingSample lerp(const RecordingSample& a, const RecordingSample& b, double u) {
  auto mix = [u](double x, double y) { return x + u * (y - x); };
  RecordingSample s;
  s.time = mix(a.time, b.time);
  s.crank = mix(a.crank, b.crank);
  s.pedal = mix(a.pedal, b.pedal);
  s.readings = {{mix(a.readings.c1.x, b.readings.c1.x), mix(a.readings.c1.y, b.readings.c1.y)},
                {mix(a.readings.c2.x, b.readings.c2.x), mix(a.readings.c2.y, b.readings.c2.y)},
                {mix(a.readings.t1.x, b.readings.t1.x), mix(a.readings.t1.y, b.readings.t1.y)},
                {mix(a.readings.t2.x, b.readings.t2.x), mix(a.readings.t2.y, b.readings.t2.y)}};
  s.has_truth = a.has_truth && b.has_truth;
  s.theta03_true = mix(a.theta03_true, b.theta03_true);
  s.theta04_true = mix(a.theta04_true, b.theta04_true);
  s.omega3_true = mix(a.omega3_true, b.omega3_true);
  s.omega4_true = mix(a.omega4_true, b.omega4_true);
  return s;
}

// omega from omega^2 and the measured alpha: continued from sample to
// sample by integrating alpha, from either starting sign; the series whose
// d omega / dt agrees better with alpha wins (a wrong start leaves its
// first stretch mirrored, which alpha contradicts).
// No accelerometer on a pedalling limb reads more than this.
constexpr double kMaxReadingG = 1000.0;

std::vector<double> signed_omega(const std::vector<double>& t, const std::vector<double>& omega2,
                                 const std::vector<double>& alpha) {
  std::vector<double> best;
  double best_residual = INFINITY;
  // A non-finite residual (a non-finite omega) loses to any finite one, and
  // the first start is kept when neither is finite: the caller refuses it.
  for (int start : {1, -1}) {
    geometry::OmegaContinuity c(start);
    std::vector<double> w;
    double residual = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      w.push_back(c.next(omega2[i], alpha[i], i > 0 ? t[i] - t[i - 1] : 0.0));
      if (i > 0) residual += std::pow((w[i] - w[i - 1]) / (t[i] - t[i - 1]) - 0.5 * (alpha[i] + alpha[i - 1]), 2);
    }
    if (best.empty() || residual < best_residual) {
      best_residual = std::isfinite(residual) ? residual : INFINITY;
      best = w;
    }
  }
  return best;
}

}  // namespace

std::vector<IntegrityIssue> check_integrity(const std::vector<RecordingSample>& s, const IntegrityOptions& o) {
  std::vector<IntegrityIssue> out;
  if (s.size() < 3) throw InputError("recording", std::to_string(s.size()) + " samples", "needs at least 3 samples");
  std::vector<double> dt, dc, dp;
  for (size_t i = 1; i < s.size(); ++i) {
    if (!(s[i].time > s[i - 1].time)) {
      throw InputError("sample " + std::to_string(i + 1), std::to_string(s[i].time),
                       "time does not increase (previous " + std::to_string(s[i - 1].time) + ")");
    }
    dt.push_back(s[i].time - s[i - 1].time);
    dc.push_back(std::abs(s[i].crank - s[i - 1].crank));
    dp.push_back(std::abs(s[i].pedal - s[i - 1].pedal));
  }
  const double period = median(dt);
  const double count = kTwoPi / o.counts_per_rev;
  const double crank_step = o.max_encoder_step > 0 ? o.max_encoder_step : 10 * median(dc) + 4 * count;
  const double pedal_step = o.max_encoder_step > 0 ? o.max_encoder_step : 10 * median(dp) + 4 * count;
  for (size_t i = 1; i < s.size(); ++i) {
    const double gap = dt[i - 1];
    if (gap > o.gap_factor * period) out.push_back({static_cast<int>(i + 1), "time_gap", gap, o.gap_factor * period});
    // A step is a jump when it exceeds the bound scaled by the (regular) time step.
    const double scale = gap / period;
    if (dc[i - 1] > crank_step * scale) out.push_back({static_cast<int>(i + 1), "encoder_jump", dc[i - 1], crank_step * scale});
    if (dp[i - 1] > pedal_step * scale) out.push_back({static_cast<int>(i + 1), "encoder_jump", dp[i - 1], pedal_step * scale});
  }
  return out;
}

std::vector<RecordingSample> fill_gaps(const std::vector<RecordingSample>& s, const std::vector<IntegrityIssue>& issues,
                                       const IntegrityOptions& o) {
  (void)o;
  std::vector<double> dt;
  for (size_t i = 1; i < s.size(); ++i) dt.push_back(s[i].time - s[i - 1].time);
  const double period = median(dt);
  std::vector<RecordingSample> in = s;
  // Encoder jumps: the sample takes its neighbours' interpolation.
  for (const IntegrityIssue& is : issues) {
    if (is.kind != "encoder_jump") continue;
    const size_t k = static_cast<size_t>(is.sample - 1);
    if (k + 1 < in.size()) {
      const RecordingSample mid = lerp(in[k - 1], in[k + 1], (in[k].time - in[k - 1].time) / (in[k + 1].time - in[k - 1].time));
      in[k].crank = mid.crank;
      in[k].pedal = mid.pedal;
    }
  }
  // Gaps are filled, not invented: all of them together may hold at most
  // as many samples as the recording itself (and at least kMinFillAllowance).
  const double allowance = std::max(static_cast<double>(in.size()), kMinFillAllowance);
  double inserted = 0;
  for (size_t i = 1; i < in.size(); ++i) {
    const double missing = std::round((in[i].time - in[i - 1].time) / period) - 1;
    if (missing > 0) inserted += missing;
    if (!(inserted <= allowance)) {
      throw InputError("sample " + std::to_string(i + 1), number_text(in[i].time - in[i - 1].time) + " s gap",
                       "filling the gaps up to here would insert " + number_text(inserted) + " samples at the median period " +
                           number_text(period) + " s, more than the " + number_text(allowance) +
                           " allowed (the recording's own length, at least " + number_text(kMinFillAllowance) + "): not a recording with gaps");
    }
  }
  std::vector<RecordingSample> out{in.front()};
  for (size_t i = 1; i < in.size(); ++i) {
    const double gap = in[i].time - in[i - 1].time;
    const int missing = static_cast<int>(std::round(gap / period)) - 1;
    for (int m = 1; m <= missing; ++m) out.push_back(lerp(in[i - 1], in[i], static_cast<double>(m) / (missing + 1)));
    out.push_back(in[i]);
  }
  return out;
}

void smooth_derivatives(const std::vector<double>& t, const std::vector<double>& v, double h, std::vector<double>* d1,
                        std::vector<double>* d2) {
  const size_t n = t.size();
  d1->assign(n, 0.0);
  d2->assign(n, 0.0);
  size_t lo = 0, hi = 0;  // the window [lo, hi) slides with i
  for (size_t i = 0; i < n; ++i) {
    while (lo < i && t[i] - t[lo] > h) ++lo;
    while (hi < n && t[hi] - t[i] <= h) ++hi;
    size_t a = std::min(lo, i >= 2 ? i - 2 : 0), b = std::max(hi, std::min(n, i + 3));
    if (b - a < 3) {
      a = n >= 3 ? std::min(a, n - 3) : 0;
      b = std::min(n, a + 3);
    }
    // Normal equations in the scaled offset u = dt / h (a 3x3 system that
    // stays well conditioned because u is centred and of order one).
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (size_t k = a; k < b; ++k) {
      const double u = (t[k] - t[i]) / h;
      const double p[3] = {1.0, u, u * u};
      for (int x = 0; x < 3; ++x) {
        r(x) += p[x] * v[k];
        for (int y = 0; y < 3; ++y) m(x, y) += p[x] * p[y];
      }
    }
    Eigen::Vector3d c = m.ldlt().solve(r);
    c(1) /= h;
    c(2) /= h * h;
    (*d1)[i] = c(1);
    (*d2)[i] = 2 * c(2);
  }
}

std::optional<TruthErrors> truth_errors(const std::vector<RecordingSample>& samples,
                                        const std::vector<KinematicsSample>& k) {
  double sq3 = 0, sq4 = 0, sw3 = 0, sw4 = 0;
  int nt = 0;
  for (size_t i = 0; i < k.size(); ++i) {
    if (!samples[i].has_truth) continue;
    sq3 += std::pow(std::remainder(k[i].theta03 - samples[i].theta03_true, kTwoPi), 2);
    sq4 += std::pow(std::remainder(k[i].theta04 - samples[i].theta04_true, kTwoPi), 2);
    sw3 += std::pow(k[i].omega3 - samples[i].omega3_true, 2);
    sw4 += std::pow(k[i].omega4 - samples[i].omega4_true, 2);
    ++nt;
  }
  if (nt == 0) return std::nullopt;
  return TruthErrors{std::sqrt(sq3 / nt), std::sqrt(sq4 / nt), std::sqrt(sw3 / nt), std::sqrt(sw4 / nt), nt};
}

std::vector<KinematicsSample> process_recording(const geometry::AccelParams& p, const std::vector<RecordingSample>& s,
                                                double half_window) {
  std::vector<double> t, c, q;
  for (const RecordingSample& x : s) {
    t.push_back(x.time);
    c.push_back(x.crank);
    q.push_back(x.pedal);
  }
  std::vector<double> w1, a1, w2, a2;
  smooth_derivatives(t, c, half_window, &w1, &a1);
  smooth_derivatives(t, q, half_window, &w2, &a2);
  std::vector<KinematicsSample> out;
  std::vector<double> w3sq, w4sq, a3, a4;
  const double most = kMaxReadingG * p.g;
  for (size_t i = 0; i < s.size(); ++i) {
    const geometry::Readings<double>& r = s[i].readings;
    for (double v : {r.c1.x, r.c1.y, r.c2.x, r.c2.y, r.t1.x, r.t1.y, r.t2.x, r.t2.y}) {
      if (!(std::abs(v) <= most)) {
        throw InputError("sample " + std::to_string(i + 1), number_text(v),
                         "an accelerometer reading beyond +-" + number_text(kMaxReadingG) + " g (g = " + number_text(p.g) +
                             " in the parameters' units)");
      }
    }
    geometry::LimbSolution<double> sol;
    if (!geometry::limb_inverse(p, c[i], w1[i], a1[i], q[i], w2[i], a2[i], s[i].readings, &sol)) {
      throw InputError("accelerometer positions", "", "singular placement (zero separation)");
    }
    KinematicsSample k;
    k.time = t[i];
    k.theta1 = c[i];
    k.omega1 = w1[i];
    k.alpha1 = a1[i];
    k.theta2 = q[i];
    k.omega2 = w2[i];
    k.alpha2 = a2[i];
    k.alpha3 = sol.calf.alpha;
    k.theta03 = sol.calf.theta;
    k.alpha4 = sol.thigh.alpha;
    k.theta04 = sol.thigh.theta;
    k.knee = sol.calf.proximal;
    k.hip = sol.thigh.proximal;
    w3sq.push_back(sol.calf.omega2);
    w4sq.push_back(sol.thigh.omega2);
    a3.push_back(sol.calf.alpha);
    a4.push_back(sol.thigh.alpha);
    out.push_back(k);
  }
  const std::vector<double> w3 = signed_omega(t, w3sq, a3), w4 = signed_omega(t, w4sq, a4);
  for (size_t i = 0; i < out.size(); ++i) {
    const KinematicsSample& k = out[i];
    for (double v : {k.theta03, k.theta04, k.alpha3, k.alpha4, k.omega1, k.alpha1, k.omega2, k.alpha2, w3[i], w4[i]}) {
      if (!std::isfinite(v)) {
        throw InputError("sample " + std::to_string(i + 1), "", "the readings and encoders give no finite limb motion there");
      }
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    out[i].omega3 = w3[i];
    out[i].omega4 = w4[i];
  }
  return out;
}

std::vector<RecordingSample> simulate_recording(const PedallingSetup& setup, const SimulatedRecordingOptions& o) {
  if (!(o.rate > 0) || !(o.seconds > 0) || !(o.noise >= 0) || !(o.counts_per_rev >= 1)) {
    throw InputError("simulate-recording", "", "rate, seconds and counts per revolution must be > 0, noise >= 0");
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<RecordingSample> out;
  const int n = static_cast<int>(std::round(o.rate * o.seconds));
  const double count = kTwoPi / o.counts_per_rev;
  for (int i = 0; i < n; ++i) {
    const double time = i / o.rate;
    const double th1 = setup.crank_speed * time;
    const geometry::LimbState<double> st = pedalling_state(setup, th1);
    RecordingSample s;
    s.time = time;
    s.crank = std::round(th1 / count) * count;
    s.pedal = std::round(st.theta2 / count) * count;
    s.readings = geometry::accelerometer_readings(setup.params, st);
    geometry::Vec2<double>* v[] = {&s.readings.c1, &s.readings.c2, &s.readings.t1, &s.readings.t2};
    for (auto* r : v) {
      r->x += o.noise * std::abs(r->x) * unit(rng);
      r->y += o.noise * std::abs(r->y) * unit(rng);
    }
    s.has_truth = true;
    s.theta03_true = st.theta03;
    s.theta04_true = st.theta04;
    s.omega3_true = st.omega3;
    s.omega4_true = st.omega4;
    out.push_back(s);
  }
  return out;
}

}  // namespace synth::problems
