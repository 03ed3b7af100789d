#include "problems/linkage/cam_proxy.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "common/units.h"
#include "geometry/cam_region.h"
#include "problems/gait/cycle_fit.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {
namespace {

// Lag samples psi_i (rad) of crank angles theta: psi_0 = 0.
std::vector<double> lag_samples(const std::vector<double>& theta, int crank_direction) {
  const double n = static_cast<double>(theta.size());
  std::vector<double> psi(theta.size());
  for (size_t i = 0; i < theta.size(); ++i) {
    psi[i] = kTwoPi * static_cast<double>(i) / n - crank_direction * (theta[i] - theta[0]);
  }
  return psi;
}

double row_dot(const std::vector<double>& m, int row, int cols, const std::vector<double>& v) {
  double s = 0;
  for (int i = 0; i < cols; ++i) s += m[static_cast<size_t>(row * cols + i)] * v[static_cast<size_t>(i)];
  return s;
}

// aux_j - (value, slope, curvature)_j . psi(theta), the first `orders` of
// them: zero when the auxiliary follower state of point j is the fit's.
// Affine in theta and aux, so the Jacobian is constant; parameter blocks:
// theta_0 .. theta_{n-1}, aux_j (size `orders`).
class FollowerDefinition : public ceres::CostFunction {
 public:
  FollowerDefinition(std::shared_ptr<const FollowerInterpolation> f, int point, int crank_direction, int orders)
      : f_(std::move(f)), j_(point), d_(crank_direction), orders_(orders) {
    set_num_residuals(orders);
    std::vector<int32_t>& sizes = *mutable_parameter_block_sizes();
    sizes.assign(static_cast<size_t>(f_->samples), 1);
    sizes.push_back(orders);
  }
  bool Evaluate(double const* const* p, double* r, double** jac) const override {
    const int n = f_->samples;
    const std::vector<double>* rows[3] = {&f_->value, &f_->slope, &f_->curvature};
    const double* aux = p[n];
    const double theta0 = p[0][0];
    for (int q = 0; q < orders_; ++q) {
      double v = 0;
      for (int i = 1; i < n; ++i) {
        const double psi = kTwoPi * i / n - d_ * (p[i][0] - theta0);
        v += (*rows[q])[static_cast<size_t>(j_ * n + i)] * psi;
      }
      r[q] = aux[q] - v;
    }
    if (jac == nullptr) return true;
    for (int q = 0; q < orders_; ++q) {
      double sum = 0;
      for (int i = 1; i < n; ++i) {
        const double a = (*rows[q])[static_cast<size_t>(j_ * n + i)];
        sum += a;
        if (jac[i]) jac[i][q] = d_ * a;
      }
      if (jac[0]) jac[0][q] = -d_ * sum;
      if (jac[n]) {
        for (int c = 0; c < orders_; ++c) jac[n][q * orders_ + c] = q == c ? 1.0 : 0.0;
      }
    }
    return true;
  }

 private:
  std::shared_ptr<const FollowerInterpolation> f_;
  int j_, d_, orders_;
};

// A condition on (aux_j, C) with aux_j of `orders` entries (the functor
// reads only the ones it needs).
template <int kResiduals, typename F>
ceres::CostFunction* on_follower(int orders, const F& f) {
  using ceres::AutoDiffCostFunction;
  if (orders == 1) return new AutoDiffCostFunction<F, kResiduals, 1, 2>(new F(f));
  if (orders == 2) return new AutoDiffCostFunction<F, kResiduals, 2, 2>(new F(f));
  return new AutoDiffCostFunction<F, kResiduals, 3, 2>(new F(f));
}

// off_span . psi(theta) = 0: the fit passes through every sample.
class Interpolates : public ceres::CostFunction {
 public:
  Interpolates(std::shared_ptr<const FollowerInterpolation> f, int crank_direction)
      : f_(std::move(f)), d_(crank_direction) {
    set_num_residuals(f_->off_span_rows);
    mutable_parameter_block_sizes()->assign(static_cast<size_t>(f_->samples), 1);
  }
  bool Evaluate(double const* const* p, double* r, double** jac) const override {
    const int n = f_->samples;
    for (int q = 0; q < f_->off_span_rows; ++q) {
      double v = 0, sum = 0;
      for (int i = 1; i < n; ++i) {
        const double a = f_->off_span[static_cast<size_t>(q * n + i)];
        v += a * (kTwoPi * i / n - d_ * (p[i][0] - p[0][0]));
        sum += a;
        if (jac && jac[i]) jac[i][q] = -d_ * a;
      }
      r[q] = v;
      if (jac && jac[0]) jac[0][q] = d_ * sum;
    }
    return true;
  }

 private:
  std::shared_ptr<const FollowerInterpolation> f_;
  int d_;
};

struct PressureCondition {
  int sigma;
  double alpha;
  template <typename T>
  bool operator()(const T* aux, const T* c, T* out) const {
    geometry::pressure_conditions(1.0, sigma, alpha, aux[0], aux[1], c, out);
    return true;
  }
};

struct CurvatureCondition {
  int sigma;
  template <typename T>
  bool operator()(const T* aux, const T* c, T* out) const {
    return geometry::pitch_curvature_of(1.0, sigma, aux[0], aux[1], aux[2], c, out);
  }
};

struct PivotDistance {
  template <typename T>
  bool operator()(const T* c, T* out) const {
    out[0] = c[0] * c[0] + c[1] * c[1];
    return true;
  }
};

// |C - B(psi_j)|^2 (units of L): the prime radius where the lag is smallest.
struct PrimeRadius {
  template <typename T>
  bool operator()(const T* aux, const T* c, T* out) const {
    using std::cos;
    using std::sin;
    const T dx = cos(aux[0]) - c[0], dy = sin(aux[0]) - c[1];
    out[0] = dx * dx + dy * dy;
    return true;
  }
};

// |C| - |C - B(psi_j)| (units of L): with R_r and the shaft radius, the
// clearance between the shaft on the carrier axis and the cam where its
// pitch curve is at B(psi_j) (the profile is R_r inside the pitch curve
// where its radius is largest).
struct ShaftClearance {
  template <typename T>
  bool operator()(const T* aux, const T* c, T* out) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const T dx = cos(aux[0]) - c[0], dy = sin(aux[0]) - c[1];
    const T cc = c[0] * c[0] + c[1] * c[1], bb = dx * dx + dy * dy;
    if (!(cc > T(1e-18)) || !(bb > T(1e-18))) return false;
    out[0] = sqrt(cc) - sqrt(bb);
    return true;
  }
};

// Margins inside the requested limits, so that what the proxy accepts at
// its points holds between them and on the exact stage's finer sampling.
constexpr double kAlphaMargin = deg_to_rad(0.1);
constexpr double kSizeMargin = 0.99;
constexpr double kShaftMargin = 0.01;  // units of L
// Points whose lag is within this of the smallest carry the prime-radius
// condition (the smallest may move while the problem is solved).
constexpr double kNearMinimum = deg_to_rad(4.0);
// A point carries its pressure condition when its pressure angle at the
// start is within this of the limit, its curvature condition when its
// pitch curvature is above this fraction of the bound.
constexpr double kPressureScreen = deg_to_rad(10.0);
constexpr double kCurvatureScreen = 0.25;
// ... its shaft-clearance condition when its pitch radius is within this
// (units of L) of the largest.
constexpr double kShaftScreen = 0.3;

}  // namespace

int max_proxy_harmonics(int samples) { return std::max(0, (samples - 1) / 2); }

CycleFitSpec proxy_fit_spec(int samples, int harmonics) {
  CycleFitSpec s;
  s.basis = geometry::BasisKind::kFourier;
  s.degree = harmonics;
  s.x0 = 0.0;
  s.x1 = 360.0;
  s.start_value = 0.0;
  s.end_value = 360.0;
  for (int i = 0; i <= samples; ++i) s.x.push_back(360.0 * i / samples);
  return s;
}

std::shared_ptr<const FollowerInterpolation> follower_interpolation(int samples, int harmonics, int points) {
  auto f = std::make_shared<FollowerInterpolation>();
  f->samples = samples;
  f->harmonics = harmonics;
  f->points = points;
  CycleFitSpec s = proxy_fit_spec(samples, harmonics);
  require_supported_degree(s, "cam proxy harmonics", harmonics);
  if (points < 8) throw InputError("cam proxy points", std::to_string(points), "must be at least 8");
  const size_t n = static_cast<size_t>(samples), m = static_cast<size_t>(points);
  f->value.assign(m * n, 0.0);
  f->slope.assign(m * n, 0.0);
  f->curvature.assign(m * n, 0.0);
  // Column i: the fit of a unit lag at sample i (the fit is linear in the
  // samples: y = x + g with g the fit of the crank's lead, g = -psi).
  Eigen::MatrixXd hat = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  const double per_rad = 180.0 / kPi;
  for (size_t i = 1; i < n; ++i) {
    s.value = s.x;
    s.value[i] -= 1.0;  // crank 1 unit behind uniform: psi_i = 1
    const CycleFit fit = fit_cycle(s);
    if (!fit.ok) throw InputError("cam proxy harmonics", std::to_string(harmonics), fit.message);
    // The fitted lag x - y(x) and its derivatives (per degree).
    auto g = [&](double x, int order) {
      const double uniform = order == 0 ? x : order == 1 ? 1.0 : 0.0;
      return uniform - fit.function(x, order);
    };
    for (size_t j = 0; j < m; ++j) {
      const double x = 360.0 * static_cast<double>(j) / static_cast<double>(m);
      f->value[j * n + i] = g(x, 0);
      f->slope[j * n + i] = g(x, 1) * per_rad;
      f->curvature[j * n + i] = g(x, 2) * per_rad * per_rad;
    }
    for (size_t k = 1; k < n; ++k) hat(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = g(s.x[k], 0);
  }
  // Rows spanning (I - hat) over samples 1..n-1: the fit interpolates iff they vanish.
  Eigen::MatrixXd residual = Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)) - hat;
  residual.row(0).setZero();
  residual.col(0).setZero();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual, Eigen::ComputeFullU);
  const Eigen::VectorXd sv = svd.singularValues();
  for (Eigen::Index k = 0; k < sv.size(); ++k) {
    if (sv(k) <= 1e-9 * std::max(1.0, sv(0))) break;
    ++f->off_span_rows;
    for (size_t i = 0; i < n; ++i) f->off_span.push_back(svd.matrixU()(static_cast<Eigen::Index>(i), k));
  }
  return f;
}

void set_interpolations(CamProxy* proxy, int samples, int harmonics) {
  proxy->interpolation = follower_interpolation(samples, harmonics, kDefaultProxyPoints);
  proxy->band_interpolation = follower_interpolation(samples, harmonics, kBandPointsPerSample * samples);
}

std::vector<geometry::FollowerState> proxy_follower(const FollowerInterpolation& f, const std::vector<double>& theta,
                                                    int crank_direction) {
  const std::vector<double> psi = lag_samples(theta, crank_direction);
  std::vector<geometry::FollowerState> out(static_cast<size_t>(f.points));
  for (int j = 0; j < f.points; ++j) {
    out[static_cast<size_t>(j)] = {row_dot(f.value, j, f.samples, psi), row_dot(f.slope, j, f.samples, psi),
                                   row_dot(f.curvature, j, f.samples, psi)};
  }
  return out;
}

double max_pitch_curvature(const CamProxy& p) {
  return geometry::max_convex_pitch_curvature(p.roller_ratio, p.undercut_margin_ratio, p.follower_length);
}

void add_cam_conditions(const CamProxy& proxy, const std::vector<int>& theta_blocks, const std::vector<double>& theta,
                        int crank_direction, CamProxyState* state, solvers::ConstrainedLeastSquares* problem) {
  using ceres::AutoDiffCostFunction;
  const FollowerInterpolation& f = *proxy.interpolation;
  const std::vector<geometry::FollowerState> start = proxy_follower(f, theta, crank_direction);
  double lowest = std::numeric_limits<double>::infinity();
  for (const geometry::FollowerState& s : start) lowest = std::min(lowest, s.psi);
  const int sigma = design_sigma(crank_direction, state->cam_direction);
  const double inf = solvers::kUnbounded, L = proxy.follower_length;
  const double kappa = max_pitch_curvature(proxy) * L;  // units of 1/L
  const double alpha = proxy.alpha_max - kAlphaMargin;
  // Only the points whose conditions come near their bounds at the start
  // carry them (the rest hold with room to spare, and every point is
  // re-checked on the result): a small problem is a fast one.
  const geometry::CamSetup cam{1.0, proxy.roller_ratio, sigma, {state->center[0], state->center[1]}};
  std::vector<int> pressure, curvature, prime, shaft;
  const bool shaft_bound = std::isfinite(proxy.min_shaft_clearance);
  double widest = 0;
  for (const geometry::FollowerState& s : start) {
    widest = std::max(widest, std::hypot(std::cos(s.psi) - state->center[0], std::sin(s.psi) - state->center[1]));
  }
  for (int j = 0; j < f.points; ++j) {
    const geometry::FollowerState& s = start[static_cast<size_t>(j)];
    if (std::abs(geometry::pressure_angle(cam, s)) >= alpha - kPressureScreen) pressure.push_back(j);
    if (geometry::pitch_curvature(cam, s) >= kCurvatureScreen * kappa) curvature.push_back(j);
    if (std::isfinite(proxy.max_prime_radius) && s.psi <= lowest + kNearMinimum) prime.push_back(j);
    const double radius = std::hypot(std::cos(s.psi) - state->center[0], std::sin(s.psi) - state->center[1]);
    if (shaft_bound && radius >= widest - kShaftScreen) shaft.push_back(j);
  }
  std::vector<int> used;
  for (const std::vector<int>* v : {&pressure, &curvature, &prime, &shaft}) used.insert(used.end(), v->begin(), v->end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  // Each point's auxiliary state holds only the derivatives its conditions
  // read (psi; dpsi for the pressure angle; ddpsi for the curvature): every
  // entry is a dense row over all crank angles, and those rows make up the
  // largest front of the factorization.
  auto has = [](const std::vector<int>& v, int j) { return std::binary_search(v.begin(), v.end(), j); };
  std::vector<int> orders(used.size());
  size_t aux_size = 0;
  for (size_t u = 0; u < used.size(); ++u) {
    orders[u] = proxy.full_follower_state || has(curvature, used[u]) ? 3 : has(pressure, used[u]) ? 2 : 1;
    aux_size += static_cast<size_t>(orders[u]);
  }
  state->follower.assign(aux_size, 0.0);
  const int cb = problem->add_block(state->center, 2);
  size_t offset = 0;
  for (size_t u = 0; u < used.size(); ++u) {
    const int j = used[u], k = orders[u];
    const geometry::FollowerState& s = start[static_cast<size_t>(j)];
    double* aux = &state->follower[offset];
    offset += static_cast<size_t>(k);
    const double values[3] = {s.psi, s.dpsi, s.ddpsi};
    std::copy(values, values + k, aux);
    const int ab = problem->add_block(aux, k);
    std::vector<int> blocks = theta_blocks;
    blocks.push_back(ab);
    problem->add_constraint(new FollowerDefinition(proxy.interpolation, j, crank_direction, k), blocks,
                            std::vector<double>(static_cast<size_t>(k), 0.0), std::vector<double>(static_cast<size_t>(k), 0.0),
                            true);
    if (has(pressure, j)) {
      problem->add_constraint(on_follower<2>(k, PressureCondition{sigma, alpha}), {ab, cb}, {-inf, 0.0}, {0.0, inf});
    }
    if (has(curvature, j)) {
      problem->add_constraint(on_follower<1>(k, CurvatureCondition{sigma}), {ab, cb}, {-inf}, {kappa});
    }
    if (has(shaft, j)) {
      const double need = (proxy.min_shaft_clearance + proxy.shaft_radius - proxy.roller_ratio * L) / L;
      problem->add_constraint(on_follower<1>(k, ShaftClearance{}), {ab, cb}, {need + kShaftMargin}, {inf});
    }
    if (has(prime, j)) {
      const double r = kSizeMargin * proxy.max_prime_radius / L;
      problem->add_constraint(on_follower<1>(k, PrimeRadius{}), {ab, cb}, {-inf}, {r * r});
    }
  }
  if (f.off_span_rows > 0) {
    std::vector<double> zero(static_cast<size_t>(f.off_span_rows), 0.0);
    problem->add_constraint(new Interpolates(proxy.interpolation, crank_direction), theta_blocks, zero, zero, true);
  }
  if (std::isfinite(proxy.max_pivot_distance)) {
    const double r = kSizeMargin * proxy.max_pivot_distance / L;
    problem->add_constraint(new AutoDiffCostFunction<PivotDistance, 1, 2>(new PivotDistance{}), {cb}, {-inf}, {r * r});
  }
}

CamProxyFigures cam_proxy_figures(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction,
                                  const CamProxyState& state) {
  const FollowerInterpolation& f = *proxy.interpolation;
  const std::vector<geometry::FollowerState> states = proxy_follower(f, theta, crank_direction);
  const double L = proxy.follower_length;
  geometry::CamSetup cam{1.0, proxy.roller_ratio, design_sigma(crank_direction, state.cam_direction),
                         {state.center[0], state.center[1]}};
  CamProxyFigures out;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, widest = 0;
  out.max_curvature = -std::numeric_limits<double>::infinity();
  for (const geometry::FollowerState& s : states) {
    widest = std::max(widest, std::hypot(std::cos(s.psi) - state.center[0], std::sin(s.psi) - state.center[1]));
    out.max_pressure_angle = std::max(out.max_pressure_angle, std::abs(geometry::pressure_angle(cam, s)));
    out.max_curvature = std::max(out.max_curvature, geometry::pitch_curvature(cam, s) / L);
    if (s.psi < lo) lo = s.psi;
    hi = std::max(hi, s.psi);
  }
  out.amplitude = hi - lo;
  out.pivot_distance = std::hypot(state.center[0], state.center[1]) * L;
  out.shaft_clearance = out.pivot_distance - widest * L + proxy.roller_ratio * L - proxy.shaft_radius;
  out.prime_radius = std::hypot(state.center[0] - std::cos(lo), state.center[1] - std::sin(lo)) * L;
  const std::vector<double> psi = lag_samples(theta, crank_direction);
  for (int q = 0; q < f.off_span_rows; ++q) {
    out.interpolation_error = std::max(out.interpolation_error, std::abs(row_dot(f.off_span, q, f.samples, psi)));
  }
  return out;
}

ProxyCam proxy_smallest_cam(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction,
                            int cam_direction, double alpha_max) {
  const std::vector<geometry::FollowerState> states = proxy_follower(*proxy.interpolation, theta, crank_direction);
  double lowest = std::numeric_limits<double>::infinity();
  for (const geometry::FollowerState& s : states) lowest = std::min(lowest, s.psi);
  const geometry::Point2 b0{std::cos(lowest), std::sin(lowest)};
  constexpr double kBox = 1000.0;  // in L, as the cam stage
  const geometry::PermissibleRegion r =
      geometry::permissible_region(1.0, design_sigma(crank_direction, cam_direction), alpha_max, states, kBox, b0);
  ProxyCam out;
  if (!r.feasible) return out;
  out.feasible = true;
  out.center[0] = r.closest.point.x;
  out.center[1] = r.closest.point.y;
  out.prime_radius = std::hypot(out.center[0] - b0.x, out.center[1] - b0.y) * proxy.follower_length;
  out.pivot_distance = std::hypot(out.center[0], out.center[1]) * proxy.follower_length;
  return out;
}

bool start_cam_proxy(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction, int cam_direction,
                     double margin, CamProxyState* state, double* start_alpha) {
  auto cam = [&](double a) { return proxy_smallest_cam(proxy, theta, crank_direction, cam_direction, a); };
  const double ceiling = deg_to_rad(89.0);
  double alpha = proxy.alpha_max;
  if (!cam(alpha).feasible) {
    if (!cam(ceiling).feasible) return false;
    double lo = alpha, hi = ceiling;
    while (hi - lo > deg_to_rad(0.1)) {
      const double mid = 0.5 * (lo + hi);
      (cam(mid).feasible ? hi : lo) = mid;
    }
    alpha = hi;
  }
  alpha = std::min(alpha + margin, ceiling);
  const ProxyCam c = cam(alpha);
  if (!c.feasible) return false;
  state->cam_direction = cam_direction;
  state->center[0] = c.center[0];
  state->center[1] = c.center[1];
  *start_alpha = alpha;
  return true;
}

}  // namespace synth::problems
