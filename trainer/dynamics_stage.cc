#include "trainer/dynamics_stage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/units.h"
#include "problems/dynamics/bill_of_materials.h"
#include "problems/dynamics/segment_table.h"
#include "problems/gait/ankle_trajectory.h"

namespace synth {

using nlohmann::json;

namespace {

constexpr int kCurvePoints = 360;  // the figures' instants (every degree of gait time, and every curve's extremes)
constexpr int kMaxInstants = 368640;  // 360 doubled ten times

// The largest change of a reported peak from one grid to the finer one, over the peak.
double peak_change(const DynamicsStage& coarse, const DynamicsStage& fine) {
  const auto largest = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  const auto series = [&](const DynamicsStage& s) {
    return std::vector<double>{largest(s.drive.leg.crank_torque), largest(s.drive.input_torque), largest(s.drive.input_power),
                               s.closure.spring.preload, s.closure.max_force};
  };
  const std::vector<double> a = series(coarse), b = series(fine);
  double change = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (b[i] > 0) change = std::max(change, std::abs(b[i] - a[i]) / b[i]);
  }
  return change;
}

json extremes_json(const problems::Extremes& e) {
  return {{"min", e.min}, {"min_x_deg", e.min_x_deg}, {"max", e.max}, {"max_x_deg", e.max_x_deg}, {"rms", e.rms}};
}

json segments_json(const problems::TrainerInertia& in) {
  return {{"thigh", {{"mass_kg", in.thigh_mass}, {"com_from_hip_m", in.thigh_com}, {"inertia_kg_m2", in.thigh_inertia}}},
          {"shank", {{"mass_kg", in.shank_mass}, {"com_from_knee_m", in.shank_com}, {"inertia_kg_m2", in.shank_inertia}}},
          {"foot", {{"mass_kg", in.foot_mass}, {"com", "at the ankle"}, {"inertia_kg_m2", in.foot_inertia}}},
          {"source", "Winter, Biomechanics and Motor Control of Human Movement, Table 4.1"}};
}

json pins_json(const problems::LegDrive& leg) {
  json pins = json::array();
  for (int p = 0; p < problems::kNumTrainerPins; ++p) {
    double peak = 0, at = 0;
    for (size_t k = 0; k < leg.pin_load.size(); ++k) {
      if (leg.pin_load[k][static_cast<size_t>(p)] > peak) {
        peak = leg.pin_load[k][static_cast<size_t>(p)];
        at = leg.x_deg[k];
      }
    }
    pins.push_back({{"pin", problems::trainer_pin_name(p)}, {"max_load_n", peak}, {"max_x_deg", at}});
  }
  return pins;
}

json machine_json(const DynamicsOptions& o, const DynamicsStage& s) {
  if (!o.machine_masses) return {{"masses", false}};
  json parts = json::array();
  for (const problems::NamedMass& p : s.masses.parts) parts.push_back({{"part", p.part}, {"mass_kg", p.mass}});
  const problems::TimingAssembly& t = *s.timing;
  double peak = 0;
  for (double p : s.drive.timing_power) peak = std::max(peak, std::abs(p));
  return {{"masses", true},
          {"plate_density_kg_m3", o.plate_density_kg_m3},
          {"plate_thickness_m", o.plate_thickness_m},
          {"link_width_m", o.link_width_m},
          {"parts", parts},
          {"one_leg_kg", s.masses.total() + t.counterweight_kg},
          {"carrier_static_moment_kg_m", t.static_moment_kg_m},
          {"carrier_gravity_torque_nm", t.static_moment_kg_m * problems::kGravity},
          {"counterweight_kg", t.counterweight_kg},
          {"counterweight_radius_m", t.counterweight_radius_m},
          {"timing_peak_power_w", peak}};
}

// The gear meshes of the train (massless): each carries the cam's torque over the planet's pitch radius.
json gears_json(const problems::CamClosure& c, const problems::MachineLayout& layout) {
  const problems::GearTrain& t = layout.gears;
  const double planet = t.gears.back().pitch_radius;
  json meshes = json::array();
  for (size_t k = 0; k + 1 < t.gears.size(); ++k) {
    meshes.push_back({{"mesh", t.gears[k].name + "-" + t.gears[k + 1].name},
                      {"max_tangential_force_n", planet > 0 ? c.max_cam_torque / planet : 0.0}});
  }
  return {{"max_cam_torque_nm", c.max_cam_torque}, {"meshes", meshes}};
}

json curves_json(const DynamicsStage& s) {
  const problems::LegDrive& leg = s.drive.leg;
  const size_t n = leg.x_deg.size(), every = std::max<size_t>(1, n / kCurvePoints);
  std::set<size_t> instants;
  for (size_t k = 0; k < n; k += every) instants.insert(k);
  for (const std::vector<double>* v : {&leg.crank_torque, &s.drive.input_torque, &s.drive.input_power, &s.closure.spring_torque,
                                       &s.closure.margin, &s.closure.contact_force, &s.closure.contact_stress}) {
    instants.insert(static_cast<size_t>(std::min_element(v->begin(), v->end()) - v->begin()));
    instants.insert(static_cast<size_t>(std::max_element(v->begin(), v->end()) - v->begin()));
  }
  json x = json::array(), crank = json::array(), input = json::array(), power = json::array(), spring = json::array(),
       force = json::array(), stress = json::array(), cam = json::array();
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  for (size_t k : instants) {
    x.push_back(leg.x_deg[k]);
    crank.push_back(leg.crank_torque[k]);
    input.push_back(s.drive.input_torque[k]);
    power.push_back(s.drive.input_power[k]);
    spring.push_back(s.closure.spring_torque[k]);
    force.push_back(s.closure.contact_force[k]);
    stress.push_back(num(s.closure.contact_stress[k]));
    cam.push_back(s.closure.cam_deg[k]);
  }
  return {{"x_deg", x},           {"crank_torque_nm", crank}, {"input_torque_nm", input}, {"input_power_w", power},
          {"spring_torque_nm", spring}, {"contact_force_n", force}, {"contact_stress_pa", stress}, {"cam_deg", cam}};
}

json stage_json(const DynamicsOptions& o, const DynamicsStage& s, const problems::MachineLayout& layout) {
  const problems::LegDrive& leg = s.drive.leg;
  const problems::CamClosure& c = s.closure;
  const auto max_abs = [](const problems::Extremes& e) { return std::max(std::abs(e.min), std::abs(e.max)); };
  const problems::Extremes torque = problems::extremes(leg.x_deg, s.drive.input_torque);
  const problems::Extremes power = problems::extremes(leg.x_deg, s.drive.input_power);
  return {{"model",
           "one leg: the four-bar and a passive leg (thigh and shank hinged at a fixed hip, pinned to the coupler at the "
           "ankle; the foot on the coupler's plate, its centre of mass at the ankle), the machine's parts weighed from "
           "their geometry or massless (machine_masses), Coulomb friction in the linkage's pins (friction); the second leg the same "
           "half a cycle on"},
          {"patient_mass_kg", s.patient_mass_kg},
          {"cycle_time_s", o.cycle_time_s},
          {"stance_weight_share", o.stance_weight_share},
          {"plate_load_n", s.plate_load_n},
          {"segments", segments_json(s.inertia)},
          {"crank_torque_nm", extremes_json(problems::extremes(leg.x_deg, leg.crank_torque))},
          {"input_torque_nm", extremes_json(torque)},
          {"input_power_w", extremes_json(power)},
          {"max_input_torque_nm", max_abs(torque)},
          {"max_input_power_w", max_abs(power)},
          {"net_crank_work_j", leg.net_work_j},
          {"friction", o.friction},
          {"pin_radius_m", o.pin_radius_m},
          {"dissipated_j", leg.dissipated_j},
          {"machine", machine_json(o, s)},
          {"formulation_difference", leg.formulation_difference},
          {"newton_euler_residual", leg.max_residual},
          {"pins", pins_json(leg)},
          {"spring",
           {{"kind", "torsion, between the carrier and the crank at their pivot"},
            {"preload_nm", c.spring.preload},
            {"rate_nm_per_rad", c.spring.rate},
            {"prewind_deg", o.spring_prewind_deg},
            {"safety_factor", o.spring_safety_factor},
            {"max_torque_nm", c.spring_torque.empty() ? 0.0 : *std::max_element(c.spring_torque.begin(), c.spring_torque.end())},
            {"min_margin_nm", c.min_margin},
            {"min_margin_x_deg", c.min_margin_x_deg}}},
          {"contact",
           {{"roller_width_m", o.roller_width_m},
            {"max_force_n", c.max_force},
            {"max_force_x_deg", c.max_force_x_deg},
            {"max_stress_pa", std::isfinite(c.max_stress) ? json(c.max_stress) : json(nullptr)},
            {"max_stress_x_deg", c.max_stress_x_deg},
            {"max_pivot_side_load_n", c.max_pivot_side_load}}},
          {"gears", gears_json(c, layout)},
          {"instants", static_cast<int>(leg.x_deg.size())},
          {"peak_convergence", s.peak_convergence},
          {"curves", curves_json(s)}};
}

// Both legs' parts, loaded as this stage found them; the moving ones weigh
// what the drive moved (machine_mass_kg; 0 when the parts were massless).
json bom_json(const DynamicsOptions& o, const DynamicsStage& s, const problems::MachineLayout& layout,
              const problems::MachineMaterial& m) {
  problems::BomLoads loads;
  for (const std::array<double, problems::kNumTrainerPins>& at : s.drive.leg.pin_load) {
    for (size_t p = 0; p < at.size(); ++p) loads.pin_n[p] = std::max(loads.pin_n[p], at[p]);
  }
  loads.roller_n = s.closure.max_force;
  loads.spring_preload_nm = s.closure.spring.preload;
  loads.spring_rate_nm_per_rad = s.closure.spring.rate;
  const problems::TimingAssembly weighed =
      s.timing ? *s.timing : problems::timing_assembly(layout, problems::machine_masses(layout, m), o.counterweight);
  const problems::BillOfMaterials b = problems::bill_of_materials(layout, m, weighed.counterweight_kg, weighed.counterweight_radius_m,
                                                                  o.pin_radius_m, loads);
  json lines = json::array();
  for (const problems::BomLine& l : b.lines) {
    lines.push_back({{"part", l.part}, {"material", l.material}, {"thickness_m", l.thickness_m},
                     {"mass_kg", l.mass_kg ? json(*l.mass_kg) : json(nullptr)}, {"quantity", l.quantity},
                     {"moving", l.moving}, {"spec", l.spec}});
  }
  const double machine = o.machine_masses ? 2 * (s.masses.total() + s.timing->counterweight_kg) : 0.0;
  return {{"lines", lines}, {"moving_mass_kg", b.moving_mass_kg()}, {"machine_mass_kg", machine}};
}

}  // namespace

std::vector<DynamicsCheck> dynamics_checks(const DynamicsOptions& o, const DynamicsStage& s) {
  constexpr double kSameDynamics = 1e-6;
  std::vector<DynamicsCheck> out;
  const double difference = s.drive.leg.formulation_difference;
  out.push_back({"formulation_difference", difference, kSameDynamics, difference <= kSameDynamics});
  out.push_back({"peak_convergence", s.peak_convergence, kPeakConvergence, s.peak_convergence <= kPeakConvergence});
  out.push_back({"spring_margin_nm", s.closure.min_margin, 0.0, s.closure.min_margin > 0.0});
  const double torque = s.doc["max_input_torque_nm"], power = s.doc["max_input_power_w"];
  if (o.max_input_torque_nm) out.push_back({"max_input_torque_nm", torque, *o.max_input_torque_nm, torque <= *o.max_input_torque_nm});
  if (o.max_power_w) out.push_back({"max_input_power_w", power, *o.max_power_w, power <= *o.max_power_w});
  if (o.allowable_contact_stress_pa) {
    const double stress = s.closure.max_stress;  // infinite where the roller does not fit the profile
    out.push_back({"max_contact_stress_pa", stress, *o.allowable_contact_stress_pa, stress <= *o.allowable_contact_stress_pa});
  }
  return out;
}

void validate_dynamics_options(const DynamicsOptions& o) {
  if (o.patient_mass_kg) require_in_range("patient_mass_kg", *o.patient_mass_kg, 10, 300, "kg (or null)");
  require_in_range("cycle_time_s", o.cycle_time_s, 0.2, 1e6, "s");
  require_in_range("stance_weight_share", o.stance_weight_share, 0, 1, "");
  require_in_range("friction", o.friction, 0, 1, "");
  require_above_up_to("spring_prewind_deg", o.spring_prewind_deg, 0, 3600, "deg");
  require_above_up_to("spring_safety_factor", o.spring_safety_factor, 1, 10, "");
  require_above_up_to("roller_width_m", o.roller_width_m, 0, 0.5, "m");
  require_above_up_to("pin_radius_m", o.pin_radius_m, 0, 0.1, "m");
  require_above_up_to("plate_density_kg_m3", o.plate_density_kg_m3, 0, 25000, "kg/m^3");
  require_above_up_to("plate_thickness_m", o.plate_thickness_m, 0, 0.2, "m");
  require_above_up_to("link_width_m", o.link_width_m, 0, 0.5, "m");
  for (auto [key, v] : {std::pair{"max_input_torque_nm", o.max_input_torque_nm}, std::pair{"max_power_w", o.max_power_w},
                        std::pair{"allowable_contact_stress_pa", o.allowable_contact_stress_pa}}) {
    if (v && !(*v > 0 && std::isfinite(*v))) throw InputError(key, number_text(*v), "must be null or a positive number");
  }
  if (o.instants < 360 || o.instants > kMaxInstants || o.instants % 2 != 0) {
    throw InputError("instants", std::to_string(o.instants), "must be an even number in [360, " + std::to_string(kMaxInstants) + "]");
  }
}

DynamicsStage dynamics_stage(const DynamicsOptions& o, std::optional<double> height, const problems::TimingDocument& timing,
                             const problems::CamSpec& spec, const problems::CamDesign& cam,
                             const problems::MachineLayout& layout) {
  DynamicsStage s;
  const geometry::LegLengths& leg = timing.context.leg;
  const double height_m = height.value_or((leg.thigh + leg.shank) / (problems::kThighOverHeight + problems::kShankOverHeight));
  s.patient_mass_kg = o.patient_mass_kg.value_or(kBodyMassIndex * height_m * height_m);
  s.plate_load_n = o.stance_weight_share * s.patient_mass_kg * problems::kGravity;
  s.inertia = problems::leg_inertia(s.patient_mass_kg, height_m, timing.context.leg);
  problems::MachineMaterial m;
  m.plate_density = o.plate_density_kg_m3;
  m.plate_thickness = o.plate_thickness_m;
  m.link_width = o.link_width_m;
  m.roller_width = o.roller_width_m;
  if (o.machine_masses) {
    s.masses = problems::machine_masses(layout, m);
    s.inertia.crank = s.masses.crank;
    s.inertia.coupler = s.masses.coupler;
    s.inertia.rocker = s.masses.rocker;
    s.timing = problems::timing_assembly(layout, s.masses, o.counterweight);
  }
  problems::DriveSpec d;
  d.linkage = timing.context.linkage;
  d.leg = timing.context.leg;
  d.inertia = s.inertia;
  d.crank = problems::crank_of_cam(timing, spec);
  d.cycle_time_s = o.cycle_time_s;
  d.plate_load_n = s.plate_load_n;
  d.timing = s.timing;
  d.friction_arm = o.friction * o.pin_radius_m;
  problems::ClosureOptions c;
  c.prewind = deg_to_rad(o.spring_prewind_deg);
  c.safety = o.spring_safety_factor;
  c.roller_width = o.roller_width_m;
  const auto closure = [&](DynamicsStage* out) {
    out->closure = problems::cam_closure(spec, cam, out->drive.leg.x_deg, out->drive.leg.crank_torque, c);
  };
  // The instants double until no peak moves by more than kPeakConvergence
  // of itself (the coarser grid is half the finer, so its peaks are the
  // finer's at most): the figures are the finest's. Each doubling adds the
  // midpoints of the grid before.
  d.instants = o.instants;
  s.drive = problems::drive_dynamics(d);
  closure(&s);
  for (int n = o.instants; 2 * n <= kMaxInstants; n *= 2) {
    d.instants = n;
    d.offset = 0.5;
    DynamicsStage finer;
    finer.drive = problems::interleaved(s.drive, problems::drive_dynamics(d));
    closure(&finer);
    s.peak_convergence = peak_change(s, finer);
    s.drive = std::move(finer.drive);
    s.closure = std::move(finer.closure);
    if (s.peak_convergence <= kPeakConvergence) break;
  }
  s.doc = stage_json(o, s, layout);
  s.doc["bill_of_materials"] = bom_json(o, s, layout, m);
  return s;
}

}  // namespace synth
