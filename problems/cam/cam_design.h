#pragma once
// Smallest disk cam for the follower compensation profile under a pressure
// angle limit (dissertation §3.5.4, Ji & Manna 2008): the permissible region
// of cam centres (exact, CGAL), the closest centre to the base-circle roller
// position (or to the follower pivot), and, unless undercutting is allowed,
// the same problem with the pitch-curvature condition solved by Ipopt from
// there. Every design is re-checked on a finer sampling; violated fine
// samples are added as constraints and the design solved again.
//
// Frames. Design frame (geometry/cam.h): the arm angle is psi = P(x_c) and
// rises CCW. Physical carrier frame: the crank lags the carrier by P, so its
// angle relative to the carrier is -d P for a crank turning in direction d;
// both frames put the follower pivot (the crank pivot) at the origin and the
// roller at the base circle on +x. For d = +1 the physical frame is the
// mirror image (y -> -y) of the design frame, and the cam's relative
// direction flips: sigma_design = -d sigma_physical.
#include <optional>
#include <string>
#include <vector>

#include "common/outcome.h"
#include "geometry/cam.h"
#include "geometry/cam_region.h"
#include "geometry/function_basis.h"
#include "problems/timing/follower_profile.h"

namespace synth::problems {

enum class CamObjective { kPrimeRadius, kPivotDistance };
const char* to_string(CamObjective o);

// The pressure-angle limits a cam is designed for: [kMinAlphaMaxDeg,
// kMaxAlphaMaxDeg] deg (the lower end is the auto choice's grid step). Beyond 85 deg only undercut bounds the cam, tan(alpha) makes the
// problem ill-conditioned, and the undercut-free solve fails (it did from
// 88 deg); oscillating followers are built below 45-50 deg. An InputError
// naming `field` otherwise.
constexpr double kMinAlphaMaxDeg = 0.1, kMaxAlphaMaxDeg = 85.0;
void require_alpha_max(const std::string& field, double alpha_max_deg);

struct CamSpec {
  CamProfile follower;                // P(x_c), deg, over one cam turn
  int crank_direction = 1;            // d: +1 CCW, -1 CW
  int cam_direction = -1;             // relative to the carrier, physical: +1 CCW, -1 CW
  double follower_length = 0.2;       // L, m
  double roller_ratio = 0.2;          // R_r / L
  double alpha_max = 0.0;             // rad
  CamObjective objective = CamObjective::kPrimeRadius;
  bool allow_undercut = false;
  double undercut_margin_ratio = 0.1;  // convex pitch radius >= R_r (1 + this)
  // > 0: the cam centre at this distance from the follower pivot, m (the
  // gears' centre distance); the nearest such centre to the target's
  // direction that meets every condition. 0: free.
  double pivot_distance = 0;
  int samples = 3600;
  int check_factor = 10;               // re-check on samples * check_factor
  double box_half_width_ratio = 1000;  // clip box half width in L
  // Also solve the pressure-only problem with Ipopt, over every sample, from
  // a neutral start, and report how far its centre is from CGAL's.
  bool cross_check = true;
};

struct CamActive {
  std::string kind;  // "pressure_rise", "pressure_return", "undercut", "clip_box", "pivot_distance" (at: the centre's angle, physical)
  double cam_deg = 0;
};

struct CamDesign {
  // Solved: a cam. Infeasible: the permissible region is empty; at check
  // alpha_max_deg, the limit asked for (value) and the smallest with a
  // region (bound, by bisection on the exact region), or with no check when
  // none exists below 89.9 deg. Solver failure: no undercut-free centre found.
  Outcome outcome = Outcome::solver_failure("not designed");
  bool feasible() const { return outcome.solved(); }
  double half_amplitude = 0;           // rad: half the stroke of P
  int sigma_design = 1;
  double roller_radius = 0;
  geometry::Point2 center_design, center;  // design and physical frames
  double pivot_distance = 0;  // |C|
  double prime_radius = 0;    // |C - B0|: pitch curve at zero displacement
  double base_radius = 0;     // prime - R_r: the cam profile at zero displacement
  double min_pitch_radius = 0, min_profile_radius = 0, max_profile_radius = 0;  // distances from C
  double max_pressure_angle = 0, max_pressure_at_deg = 0;  // on the fine sampling, rad
  double min_convex_pitch_rho = 0, min_convex_pitch_at_deg = 0;  // m (infinite if nowhere convex)
  double min_convex_profile_rho = 0;  // pitch radius - R_r
  bool undercut = false;
  // The roller must be smaller than the prime circle, or the cam profile
  // crosses its own centre: a cam that cannot be made.
  bool positive_base = true;
  std::vector<CamActive> active;
  geometry::PermissibleRegion region;  // design frame, on the final sample set
  std::vector<geometry::Point2> rise_envelope, return_envelope;  // design frame
  geometry::Point2 region_optimum;     // CGAL's closest point (design frame)
  std::optional<geometry::Point2> ipopt_center;  // design frame
  std::string ipopt_status;
  double cgal_ipopt_difference = 0;  // |C_cgal - C_ipopt| / L when both solve the same problem
  bool same_problem = false;         // true when no undercut constraint is imposed or active
  int refinement_rounds = 0;
  // Drawing (physical frame, cam body at zero rotation, one point per sample).
  std::vector<geometry::Point2> profile, pitch_curve;
};

// Design-frame follower states at n equally spaced cam angles.
std::vector<geometry::FollowerState> follower_states(const CamProfile& p, int n);
geometry::FollowerState follower_state(const CamProfile& p, double theta);

// Throws synth::InputError for bad numbers in the spec.
CamDesign design_cam(const CamSpec& spec);

geometry::Point2 to_physical(geometry::Point2 design, int crank_direction);

}  // namespace synth::problems
