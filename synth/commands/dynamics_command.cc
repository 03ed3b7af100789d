#include "synth/commands/dynamics_command.h"

#include <iomanip>
#include <sstream>
#include <ostream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/cam/cam_json.h"
#include "synth/commands/unsolved_exit.h"
#include "synth/io/atomic_file.h"
#include "synth/io/csv_table.h"
#include "trainer/design_config.h"
#include "trainer/pipeline.h"

namespace synth {

using nlohmann::json;

namespace {

const json& section(const json& doc, const char* key, const std::string& file) {
  if (!doc.is_object() || !doc.contains(key) || !doc[key].is_object()) {
    throw InputError(file, key, "not a design.json of synth design: no \"" + std::string(key) + "\" section");
  }
  return doc[key];
}

std::string curves_csv(const DynamicsStage& s) {
  std::vector<std::vector<double>> rows;
  const problems::LegDrive& leg = s.drive.leg;
  for (size_t k = 0; k < leg.x_deg.size(); ++k) {
    rows.push_back({leg.x_deg[k], leg.crank_torque[k], s.drive.input_torque[k], s.drive.input_power[k],
                    s.closure.spring_torque[k], s.closure.contact_force[k], s.closure.contact_stress[k] / 1e6,
                    s.closure.cam_deg[k]});
  }
  return format_csv_table({"x_deg", "crank_torque_nm", "input_torque_nm", "input_power_w", "spring_torque_nm",
                           "contact_force_n", "contact_stress_mpa", "cam_deg"},
                          rows);
}

void print_summary(const json& d, const DynamicsOptions& o, const std::vector<DynamicsCheck>& checks, std::ostream& out) {
  const auto num = [&](const json& v) { return v.get<double>(); };
  out << std::fixed << std::setprecision(2);
  out << "dynamics (" << num(d["patient_mass_kg"]) << " kg, cycle " << o.cycle_time_s << " s, " << o.stance_weight_share * 100
      << " % of body weight on the plate in stance, " << (o.machine_masses ? "parts weighed" : "massless machine")
      << ", friction " << o.friction << "; x: gait time, deg of the cycle)\n";
  const auto range = [&](const char* what, const json& e, const char* unit, const char* sign) {
    out << "  " << what << " " << num(e["min"]) << " (x " << std::setprecision(1) << num(e["min_x_deg"]) << ") to "
        << std::setprecision(2) << num(e["max"]) << " (x " << std::setprecision(1) << num(e["max_x_deg"]) << ") "
        << std::setprecision(2) << unit << ", RMS " << num(e["rms"]) << "; " << sign << "\n";
  };
  range("crank torque per leg", d["crank_torque_nm"], "N m", "+ drives the crank forward");
  range("input torque, both legs", d["input_torque_nm"], "N m", "+ the motor drives, - it brakes");
  range("input power, both legs", d["input_power_w"], "W", "+ the motor drives, - it brakes");
  const json& sp = d["spring"];
  out << "  torsion spring: preload " << num(sp["preload_nm"]) << " N m, rate " << num(sp["rate_nm_per_rad"])
      << " N m/rad, largest torque " << num(sp["max_torque_nm"]) << " N m; least margin " << num(sp["min_margin_nm"])
      << " N m at x " << std::setprecision(1) << num(sp["min_margin_x_deg"]) << "\n" << std::setprecision(2);
  const json& c = d["contact"];
  out << "  cam contact: force up to " << num(c["max_force_n"]) << " N; Hertz stress up to ";
  if (c["max_stress_pa"].is_null()) {
    out << "infinite (the roller does not fit the profile)\n";
  } else {
    out << num(c["max_stress_pa"]) / 1e6 << " MPa at x " << std::setprecision(1) << num(c["max_stress_x_deg"]) << " ("
        << num(c["roller_width_m"]) * 1000 << " mm roller)\n" << std::setprecision(2);
  }
  out << "  largest pin loads (N):";
  for (const json& p : d["pins"]) out << " " << p["pin"].get<std::string>() << " " << std::setprecision(0) << num(p["max_load_n"]);
  out << std::setprecision(2) << "\n  gears: cam torque up to " << num(d["gears"]["max_cam_torque_nm"]) << " N m";
  for (const json& m : d["gears"]["meshes"]) out << ", " << m["mesh"].get<std::string>() << " " << num(m["max_tangential_force_n"]) << " N";
  out << "\n";
  if (d["machine"]["masses"].get<bool>()) {
    const json& m = d["machine"];
    out << "  machine: one leg " << num(m["one_leg_kg"]) << " kg; the carrier's static moment " << num(m["carrier_static_moment_kg_m"])
        << " kg m (" << num(m["carrier_gravity_torque_nm"]) << " N m on its half of the shaft), counterweight "
        << num(m["counterweight_kg"]) << " kg at " << std::setprecision(3) << num(m["counterweight_radius_m"]) << " m\n"
        << std::setprecision(2);
  }
  out << "  crank work over a cycle " << num(d["net_crank_work_j"]) << " J (pins' friction " << num(d["dissipated_j"]) << " J)\n";
  out << "  checks:";
  for (const DynamicsCheck& k : checks) out << " " << k.check << (k.pass ? " pass" : " FAIL");
  out << std::scientific << std::setprecision(1) << " (Newton-Euler against the power balance "
      << num(d["formulation_difference"]) << " of the peak power; peaks within " << num(d["peak_convergence"]) << " at "
      << d["instants"].get<int>() << " instants)\n";
}

}  // namespace

int run_dynamics(const DynamicsCommandOptions& o, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> inputs{o.design_file};
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}}, inputs);
  const json doc = read_json_file(o.design_file, "--design");
  DesignConfig config;
  apply_config_json(section(doc, "config", o.design_file), o.design_file + ": config", &config);
  for (const std::string& s : o.settings) {
    if (s.rfind("dynamics.", 0) != 0) throw InputError("--set", s, "only dynamics.KEY=VALUE: the design itself is fixed");
    apply_config_setting(s, &config, "--set");
  }
  validate_design_config(config);
  const problems::TimingDocument timing = problems::timing_document_from_json(section(doc, "timing", o.design_file), o.design_file);
  const json& cam_doc = section(section(doc, "cam", o.design_file), "cam", o.design_file + ": cam");
  problems::CamSpec spec;
  problems::CamDesign cam;
  named_by_origin_in("cam", config, [&] {
    CamStageOptions c = config.cam;
    c.direction = cam_doc.value("direction", "");
    spec = cam_options_spec(c);
    spec.follower = problems::cam_profile(timing, cam_profile_source(c.profile));
    spec.crank_direction = timing.direction;
  });
  cam = problems::placed_cam_from_json(spec, cam_doc, o.design_file);
  DynamicsStage stage;
  try {
    stage = dynamics_stage(config.dynamics, config.linkage.height_m, timing, spec, cam,
                           problems::machine_layout(timing, spec, cam, config.cam.shaft_radius_m,
                                                    1e-3 * config.cam.gear_module_mm, "cam.gear_module_mm"));
  } catch (const InfeasibleError& e) {
    return unsolved_exit(Outcome::infeasible(e.what()), err);
  }
  // The stage's checks, as synth design makes them: a missed one writes nothing.
  const std::vector<DynamicsCheck> checks = dynamics_checks(config.dynamics, stage);
  for (const DynamicsCheck& c : checks) {
    if (c.pass) continue;
    std::ostringstream m;
    m << "stage dynamics: check " << c.check << " failed: " << c.value << " (bound " << c.bound << ")";
    return unsolved_exit(Outcome::missed(c.check, c.value, c.bound, m.str()), err);
  }
  const std::string text = stage.doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}, {"--csv", o.csv_file, o.csv_file.empty() ? "" : curves_csv(stage)}}, inputs);
  if (o.json_stdout) {
    out << text;
  } else {
    print_summary(stage.doc, config.dynamics, checks, out);
  }
  return 0;
}

}  // namespace synth
