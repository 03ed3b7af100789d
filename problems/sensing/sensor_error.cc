#include "problems/sensing/sensor_error.h"

#include <ceres/jet.h>

#include <cmath>
#include <random>

#include "common/input_error.h"
#include "common/units.h"

namespace synth::problems {
namespace {

using J = ceres::Jet<double, 8>;
using geometry::Readings;
using geometry::Vec2;

double* component(Readings<double>& r, int k) {
  Vec2<double>* v[] = {&r.c1, &r.c2, &r.t1, &r.t2};
  return k % 2 == 0 ? &v[k / 2]->x : &v[k / 2]->y;
}

Readings<J> seeded(const Readings<double>& r) {
  Readings<double> copy = r;
  Readings<J> out;
  Vec2<J>* v[] = {&out.c1, &out.c2, &out.t1, &out.t2};
  for (int k = 0; k < 8; ++k) {
    J j(*component(copy, k), k);
    (k % 2 == 0 ? v[k / 2]->x : v[k / 2]->y) = j;
  }
  return out;
}

void summarize(SegmentError* e) {
  auto stats = [](const std::vector<double>& v, double* mx, double* mean) {
    *mx = 0;
    *mean = 0;
    for (double x : v) {
      *mx = std::max(*mx, x);
      *mean += x / static_cast<double>(v.size());
    }
  };
  stats(e->linear_deg, &e->max_linear, &e->mean_linear);
  if (!e->monte_carlo_deg.empty()) stats(e->monte_carlo_deg, &e->max_monte_carlo, &e->mean_monte_carlo);
  double unused = 0;
  if (!e->thesis_form_deg.empty()) stats(e->thesis_form_deg, &e->max_thesis_form, &unused);
  stats(e->bound_deg, &e->max_bound, &unused);
}

void noise_scales(const Readings<double>& r, const SensorErrorOptions& o, double* sigma) {
  Readings<double> copy = r;
  for (int k = 0; k < 8; ++k) {
    sigma[k] = o.basis == PrecisionBasis::kRelative ? o.precision * std::abs(*component(copy, k)) : o.precision * o.full_scale;
  }
}

}  // namespace

AngleUncertainty linear_uncertainty(const PedallingSetup& setup, double th1, const SensorErrorOptions& o) {
  const geometry::AccelParams& p = setup.params;
  const geometry::LimbState<double> st = pedalling_state(setup, th1);
  const Readings<double> r = geometry::accelerometer_readings(p, st);
  double sigma[8];
  noise_scales(r, o, sigma);
  geometry::LimbSolution<J> sj;
  const J z1(st.theta1), z2(st.omega1), z3(st.alpha1), z4(st.theta2), z5(st.omega2), z6(st.alpha2);
  if (!geometry::limb_inverse(p, z1, z2, z3, z4, z5, z6, seeded(r), &sj)) {
    throw InputError("accelerometers", "", "singular placement: the two accelerometers of a segment coincide");
  }
  double var3 = 0, var4 = 0, var_k = 0;
  AngleUncertainty u;
  // Eq. 3.51 (theta03's variance from the readings' precision) and Eq. 3.67
  // (that of k = sin theta03, Eq. 3.73), with the exact derivatives of the
  // inverse model by Jets in place of the chain rule of Eq. 3.52 to Eq. 3.66
  // and Eq. 3.68 to Eq. 3.71 (and Eq. 3.74 and Eq. 3.75 for the sine form).
  for (int k = 0; k < 8; ++k) {
    u.calf_bound += std::abs(sj.calf.theta.v[k]) * sigma[k];
    u.thigh_bound += std::abs(sj.thigh.theta.v[k]) * sigma[k];
    var3 += std::pow(sj.calf.theta.v[k] * sigma[k], 2);
    var4 += std::pow(sj.thigh.theta.v[k] * sigma[k], 2);
    var_k += std::pow(sj.calf.sin_form.v[k] * sigma[k], 2);
  }
  u.calf = std::sqrt(var3);
  u.thigh = std::sqrt(var4);
  // Eq. 3.72: S_theta = S_k / |cos theta03| with k = sin theta03.
  u.calf_thesis_form = std::sqrt(var_k) / std::abs(std::cos(st.theta03));
  return u;
}

SensorError sensor_error(const PedallingSetup& setup, const SensorErrorOptions& o) {
  if (!(o.precision > 0) || !std::isfinite(o.precision)) {
    throw InputError("precision", std::to_string(o.precision * 100), "must be a percentage > 0");
  }
  const geometry::AccelParams& p = setup.params;
  auto coincide = [](Vec2<double> a, Vec2<double> b) { return a.x == b.x && a.y == b.y; };
  if (coincide(p.rc1, p.rc2) || coincide(p.rt1, p.rt2)) {
    throw InputError("accelerometer separation", "0",
                     "the two accelerometers of a segment coincide: the 2x2 system of Eq. 3.19 is singular");
  }
  SensorError out;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> unit_noise(0.0, 1.0);
  for (int i = 0; i < o.crank_samples; ++i) {
    const double th1 = kTwoPi * i / o.crank_samples;
    const geometry::LimbState<double> st = pedalling_state(setup, th1);
    const Readings<double> r = geometry::accelerometer_readings(p, st);
    double sigma[8];
    noise_scales(r, o, sigma);
    const AngleUncertainty u = linear_uncertainty(setup, th1, o);
    out.crank_deg.push_back(rad_to_deg(th1));
    out.calf.linear_deg.push_back(rad_to_deg(u.calf));
    out.thigh.linear_deg.push_back(rad_to_deg(u.thigh));
    out.calf.bound_deg.push_back(rad_to_deg(u.calf_bound));
    out.thigh.bound_deg.push_back(rad_to_deg(u.thigh_bound));
    out.calf.thesis_form_deg.push_back(rad_to_deg(u.calf_thesis_form));
    if (o.monte_carlo > 0) {
      double s3 = 0, s4 = 0;
      for (int m = 0; m < o.monte_carlo; ++m) {
        Readings<double> q = r;  // copy of the exact readings
        for (int k = 0; k < 8; ++k) *component(q, k) += sigma[k] * unit_noise(rng);
        geometry::LimbSolution<double> sol;
        geometry::limb_inverse(p, st.theta1, st.omega1, st.alpha1, st.theta2, st.omega2, st.alpha2, q, &sol);
        s3 += std::pow(std::remainder(sol.calf.theta - st.theta03, kTwoPi), 2);
        s4 += std::pow(std::remainder(sol.thigh.theta - st.theta04, kTwoPi), 2);
      }
      out.calf.monte_carlo_deg.push_back(rad_to_deg(std::sqrt(s3 / o.monte_carlo)));
      out.thigh.monte_carlo_deg.push_back(rad_to_deg(std::sqrt(s4 / o.monte_carlo)));
    }
  }
  summarize(&out.calf);
  summarize(&out.thigh);
  out.thigh.thesis_form_deg.clear();
  return out;
}

}  // namespace synth::problems
