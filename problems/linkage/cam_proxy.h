#pragma once
// What the linkage problem knows of the cam it will need (co-design of the
// linkage, its timing and the cam; SPEC.md "The machine as a whole").
//
// The chain: the crank angles theta_i at gait times x_i = 2 pi i / n give
// the timing lag psi_i = x_i - d (theta_i - theta_0), the crank's lag behind
// the carrier; the timing stage's own periodic fit of those samples (a
// Fourier series, problems/gait/cycle_fit, so the cycle's seam is a sample like
// every other) is the follower motion psi(phi) the cam must produce, up to
// a constant shift. The proxy imposes, at `points` equally spaced cam
// angles, what makes a cam exist and stay small: a cam centre C (two more
// variables) inside every pressure-angle half-plane (geometry/cam.h), the
// pitch curvature below the undercut bound, C within a pivot distance of
// the follower pivot and within a prime radius of the roller's base-circle
// position. The proxy is never the judge: the exact cam stage (CGAL region,
// Ipopt, fine re-check, simulation) is.
//
// Units: the cam centre in units of the follower length L (as the cam
// stage solves it), angles in rad.
#include <limits>
#include <memory>
#include <vector>

#include "geometry/cam.h"
#include "problems/gait/cycle_fit.h"

namespace synth::solvers {
class ConstrainedLeastSquares;
}

namespace synth::problems {

// The linear map from the lag samples psi_1..psi_{n-1} (psi_0 = 0) to the
// fitted follower motion and its first two derivatives (per rad of cam
// angle) at `points` equally spaced cam angles, and the conditions under
// which the fit passes through every sample. Row-major matrices.
struct FollowerInterpolation {
  int samples = 0;    // n, the distinct gait samples
  int harmonics = 0;  // Fourier degree of the timing fit
  int points = 0;     // cam angles 2 pi j / points
  std::vector<double> value, slope, curvature;  // points x samples (column 0 is zero)
  int off_span_rows = 0;
  std::vector<double> off_span;  // off_span_rows x samples: off_span psi = 0 iff the fit interpolates
};

// Cam angles at which the proxy's conditions are imposed: every 2 deg,
// eight per shortest period of the highest harmonic the samples carry.
constexpr int kDefaultProxyPoints = 180;

// The most harmonics n lag samples carry (with y(0) = 0 pinned): (n - 1) / 2.
int max_proxy_harmonics(int samples);

// The timing stage's fit of a cam-aware design (Fourier of `harmonics`,
// y(0) = 0, y(360) = 360) at the gait times of `samples` samples and the
// seam (x = 360), values to be filled in.
CycleFitSpec proxy_fit_spec(int samples, int harmonics);

// Built from the same fit the timing stage runs (Fourier, y(0) = 0,
// y(360) = 360). Throws InputError if the samples cannot carry the harmonics.
std::shared_ptr<const FollowerInterpolation> follower_interpolation(int samples, int harmonics, int points);

// Gait times per gait sample at which the linkage problem holds the hip and
// knee bands: the sample itself and three between it and the next (1.8 deg
// apart for 51 samples).
constexpr int kBandPointsPerSample = 4;

struct CamProxy {
  double alpha_max = 0.0;        // rad
  int cam_direction = 0;         // physical, relative to the carrier: +1 CCW, -1 CW, 0 either (the search tries both)
  double follower_length = 0.2;  // L, m
  double roller_ratio = 0.2;     // R_r / L
  double undercut_margin_ratio = 0.1;  // convex pitch radius >= R_r (1 + this), as the cam stage
  double max_pivot_distance = std::numeric_limits<double>::infinity();  // m
  double max_prime_radius = std::numeric_limits<double>::infinity();    // m: the base radius bound plus R_r
  // The main input shaft on the carrier axis (the crank pivot): the cam,
  // turning about its centre, keeps at least this clearance from a shaft of
  // shaft_radius (|C| - largest profile radius - shaft radius); NaN: no bound
  // (the cam then sweeps over the shaft in a plane of its own).
  double min_shaft_clearance = std::numeric_limits<double>::quiet_NaN();  // m
  double shaft_radius = 0.015;  // m
  // Every point's auxiliary state holds psi, dpsi and ddpsi whatever its
  // conditions read (false: only what they read, a smaller factorization;
  // the full state regularizes the crank angles more where Ipopt corrects
  // the inertia, and walks some steps the compact one does not).
  bool full_follower_state = false;
  std::shared_ptr<const FollowerInterpolation> interpolation;
  // The same fit at kBandPointsPerSample points per sample (the timing
  // between the samples, where the bands are held); null: bands at the samples only.
  std::shared_ptr<const FollowerInterpolation> band_interpolation;
  // rad: the bands between the samples widened by this, in the problem and
  // its exact check (the start of a walk to the cam-aware problem; 0 at its end).
  double band_relaxation = 0.0;
};
// Sets both interpolations of `proxy` for `samples` gait samples.
void set_interpolations(CamProxy* proxy, int samples, int harmonics);

// The proxy's variables in a linkage state.
struct CamProxyState {
  int cam_direction = 0;     // the direction this state's cam is designed for (+1 / -1)
  double center[2] = {0, 0};  // C / L, design frame of the unshifted lag
  // psi and, where its conditions read them, dpsi and ddpsi (auxiliary
  // variables) at each point that carries a condition in the problem last
  // built (see add_cam_conditions)
  std::vector<double> follower;
};

// sigma in the design frame (problems/cam/cam_design.h): -d sigma_physical.
inline int design_sigma(int crank_direction, int cam_direction) { return -crank_direction * cam_direction; }

// The fitted follower motion of crank angles theta (one per sample) at the proxy's points.
std::vector<geometry::FollowerState> proxy_follower(const FollowerInterpolation& f, const std::vector<double>& theta,
                                                    int crank_direction);

// Adds the proxy's variables (state->center, state->follower, which are set
// from theta first) and conditions to the problem. theta_blocks are the
// crank angles' blocks (theta values given for the start). Only the points
// whose conditions come near their bounds at the start (state->center)
// carry them: the caller re-checks every point on the result
// (cam_proxy_figures) and builds again from there if one is violated.
void add_cam_conditions(const CamProxy& proxy, const std::vector<int>& theta_blocks, const std::vector<double>& theta,
                        int crank_direction, CamProxyState* state, solvers::ConstrainedLeastSquares* problem);

// The proxy's figures for a state, from theta itself (not the auxiliary
// variables): what the proxy believes, never a reported result.
struct CamProxyFigures {
  double max_pressure_angle = 0;  // rad, at the points (pi/2 and above: C is not behind the roller)
  double max_curvature = 0;       // 1/m of the pitch curve (positive: convex)
  double pivot_distance = 0;      // m
  double prime_radius = 0;        // m, to the roller at the smallest lag
  double interpolation_error = 0; // rad, largest |fit - sample|
  double shaft_clearance = 0;     // m: |C| - largest pitch radius + R_r - shaft radius
  double amplitude = 0;           // rad, range of the fitted lag
};
CamProxyFigures cam_proxy_figures(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction,
                                  const CamProxyState& state);
// The curvature bound (1/m) of the proxy.
double max_pitch_curvature(const CamProxy& proxy);

// The proxy's smallest cam for crank angles theta at alpha_max (rad): the
// point of the permissible region of the proxy's points (pressure angle
// only, exact) closest to the base-circle roller. For comparison with the
// exact cam stage and to start the proxy; never a reported result.
struct ProxyCam {
  bool feasible = false;
  double center[2] = {0, 0};     // units of L, design frame of the unshifted lag
  double prime_radius = 0;       // m
  double pivot_distance = 0;     // m
};
ProxyCam proxy_smallest_cam(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction,
                            int cam_direction, double alpha_max);

// A start for the proxy on a linkage that was not designed for it: the
// smallest alpha_max (>= the proxy's, to 0.1 deg, below 89 deg) whose
// permissible region (exact, at the points) is not empty, plus `margin`,
// and the region's point closest to the base-circle roller there.
// False if no region exists below 89 deg.
bool start_cam_proxy(const CamProxy& proxy, const std::vector<double>& theta, int crank_direction, int cam_direction,
                     double margin, CamProxyState* state, double* start_alpha);

}  // namespace synth::problems
