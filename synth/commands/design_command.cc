#include "synth/commands/design_command.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "common/read_json.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/timing/gear_train.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/machine/machine_extent.h"
#include "synth/io/atomic_file.h"
#include "synth/report/cam_drawing.h"
#include "synth/io/interrupt_cleanup.h"
#include "synth/report/report_figures.h"
#include "synth/report/bom_csv.h"
#include "synth/report/report_html.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {
namespace {

using nlohmann::json;

const std::string kStagingPrefix = ".synth-staging-";

// Staging folders of runs that died without cleaning up (SIGKILL, power
// loss): their process no longer exists.
void remove_stale_staging(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0) continue;
    const std::string pid = name.substr(kStagingPrefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long p = std::stol(pid);
    if (p > 0 && (::kill(static_cast<pid_t>(p), 0) == 0 || errno == EPERM)) continue;  // still running
    fs::remove_all(e.path(), ec);
  }
}

// This run's staging folder inside DIR.
std::filesystem::path staging_path(const std::string& dir) {
  return std::filesystem::path(dir) / (kStagingPrefix + std::to_string(static_cast<long>(::getpid())));
}

// The last, the bill of materials, only for a patient's design (the
// dynamics stage makes it); a stale one goes when it is not written.
const char* const kDesignFiles[] = {"design.json", "cam.dxf", "report.html", "bom.csv"};

// Before any stage runs: DIR is a folder synth may write into (or one it
// may create), and each file it writes there is a regular file or absent.
// A link or a device named design.json is refused, not replaced.
void check_design_folder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw InputError("-o", dir, "exists and is not a directory");
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError("-o", dir, std::string("cannot write into the directory: ") + std::strerror(errno));
    for (const char* f : kDesignFiles) {
      const fs::path p = fs::path(dir) / f;
      const fs::file_status fst = fs::symlink_status(p, ec);
      if (fs::exists(fst) && !fs::is_regular_file(fst)) {
        throw InputError("-o", p.string(), "is not a regular file: synth design writes design.json, cam.dxf, report.html and bom.csv as files");
      }
    }
    return;
  }
  fs::path parent = fs::path(dir).parent_path();
  while (!parent.empty() && !fs::exists(parent, ec)) parent = parent.parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) throw InputError("-o", dir, parent.string() + " is not a directory");
  if (::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw InputError("-o", dir, "cannot create the directory in " + parent.string() + ": " + std::strerror(errno));
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> shortcut_settings(const DesignShortcuts& s) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto length = [&out](const char* flag, const char* key, const std::optional<double>& v) {
    if (!v) return;
    if (!std::isfinite(*v)) throw InputError(flag, number_text(*v), "must be a finite number");
    out.emplace_back(flag, std::string(key) + "=" + json(*v).dump());
  };
  length("--height", "linkage.height_m", s.height);
  length("--thigh", "linkage.thigh_m", s.thigh);
  length("--shank", "linkage.shank_m", s.shank);
  if (!s.gait.empty()) out.emplace_back("--gait", "linkage.gait_file=" + json(s.gait).dump());
  return out;
}


void load_design_config(const std::string& config_file, const std::vector<std::string>& settings, DesignConfig* c,
                        const std::vector<std::pair<std::string, std::string>>& shortcuts) {
  if (!config_file.empty()) {
    apply_config_json(read_json_file(config_file, "--config"), config_file, c);
  }
  for (const auto& [flag, setting] : shortcuts) apply_config_setting(setting, c, flag);
  for (const std::string& s : settings) apply_config_setting(s, c, "--set");
}


int run_design(const DesignCommandOptions& o, std::ostream& out, std::ostream& err) {
  DesignConfig config;
  load_design_config(o.config_file, o.settings, &config, o.shortcuts);
  if (o.print_config) {
    out << config_to_json(config).dump(1) << "\n";
    return 0;
  }
  if (o.output_dir.empty()) throw InputError("-o", "", "needs a directory");
  check_design_folder(o.output_dir);
  // A killed run's staging folder goes whatever this run's outcome (exit 3 too).
  if (std::filesystem::is_directory(o.output_dir)) remove_stale_staging(o.output_dir);
  config.linkage.quiet = config.timing.quiet = config.cam.quiet = o.quiet;
  const DesignRun run = run_pipeline(config, err);
  if (!run.outcome.solved()) return unsolved_exit(run.outcome, err);
  const LinkageStage& linkage = run.linkage;
  const TimingStage& timing = run.timing;
  const CamStage& cam = run.cam;
  const std::vector<DesignCheck>& checks = run.checks;
  const problems::LinkageEvaluation& ev = linkage.result.evaluation;
  const problems::CamDesign& d = cam.design;
  const problems::CamSimulation& sim = cam.simulation;
  const int outside = sim.right.outside_band + sim.left.outside_band;

  problems::MachineExtent extent;
  const Outcome machine = design_extent(cam, &extent);
  if (!machine.solved()) return unsolved_exit(machine, err);
  const json doc = design_document(config, run, extent, o.config_file, o.settings);
  const std::string text = doc.dump(1) + "\n";
  // All or nothing: every file is written into a private staging folder
  // inside DIR and moved into place only when all of them are complete, so
  // an interrupted or failed run leaves no half-written design in DIR.
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool created = !fs::exists(o.output_dir, ec);
  fs::create_directories(o.output_dir, ec);
  if (ec) throw InputError("-o", o.output_dir, "cannot create the directory: " + ec.message());
  // A failed write leaves DIR as it found it: absent, if this run made it.
  const auto undo = [&] {
    fs::remove_all(staging_path(o.output_dir), ec);
    if (created) fs::remove(o.output_dir, ec);  // only if empty
  };
  remove_stale_staging(o.output_dir);
  const fs::path staging = staging_path(o.output_dir);
  // An interrupt (SIGINT, SIGTERM, SIGHUP) removes the staging folder (the
  // guard is there before the folder is), and, once the files are being
  // moved into place, the moved ones too: a design is in DIR whole or not
  // at all.
  const RemoveOnInterrupt staging_guard(staging.string(), true);
  try {
    fs::create_directories(staging, ec);
    if (ec) throw InputError("-o", staging.string(), "cannot create the staging directory: " + ec.message());
    const bool bom = doc.contains("dynamics") && doc["dynamics"].contains("bill_of_materials");
    std::vector<std::string> files(std::begin(kDesignFiles), std::end(kDesignFiles) - (bom ? 0 : 1));
    std::vector<std::unique_ptr<RemoveOnInterrupt>> guards;
    for (const std::string& f : files) guards.push_back(std::make_unique<RemoveOnInterrupt>((staging / f).string(), false));
    write_file_atomically((staging / files[0]).string(), text);
    write_cam_dxf((staging / files[1]).string(), d);
    write_file_atomically((staging / files[2]).string(), report_html(doc, report_figures(linkage, timing, cam, extent)));
    if (bom) write_file_atomically((staging / files[3]).string(), bom_csv(doc["dynamics"]["bill_of_materials"]));
    check_design_folder(o.output_dir);  // again: the run took a while
    for (const std::string& f : files) guards.push_back(std::make_unique<RemoveOnInterrupt>((fs::path(o.output_dir) / f).string(), false));
    for (const std::string& f : files) fs::rename(staging / f, fs::path(o.output_dir) / f);
    if (!bom) fs::remove(fs::path(o.output_dir) / kDesignFiles[3], ec);
    guards.clear();
  } catch (...) {
    undo();
    throw;
  }
  fs::remove_all(staging, ec);
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  const geometry::FourBar& fb = linkage.result.design.linkage;
  out << std::fixed << std::setprecision(4);
  std::string reported;
  for (const DesignCheck& c : checks) {
    if (!c.pass) reported += (reported.empty() ? "" : ", ") + c.check;
  }
  out << "design: every " << (reported.empty() ? "" : "enforced ") << "check passed (" << checks.size() << " checks"
      << (reported.empty() ? "" : "; not met, reported only: " + reported) << "); written to " << o.output_dir
      << "/ (design.json, report.html, cam.dxf" << (doc.contains("dynamics") ? ", bom.csv" : "") << ")\n";
  out << "  linkage: J " << ev.sum_distance << " m, crank " << fb.crank() << " m, transmission "
      << std::setprecision(1) << rad_to_deg(ev.transmission_min) << "-" << rad_to_deg(ev.transmission_max)
      << " deg, timing lag range " << rad_to_deg(ev.lag_range) << " deg\n";
  out << std::setprecision(2) << "  timing: degree " << timing.timing.degree << ", hip F " << timing.timing.joints.hip_F_deg2
      << ", knee F " << timing.timing.joints.knee_F_deg2 << " deg^2; follower amplitude "
      << timing.follower.fit.amplitude_deg << " deg\n";
  out << std::setprecision(4) << "  cam (" << (cam.spec.cam_direction > 0 ? "ccw" : "cw") << ", alpha_max " << std::setprecision(1)
      << rad_to_deg(cam.spec.alpha_max) << (config.cam.alpha_max_deg ? " deg" : " deg, auto") << std::setprecision(4)
      << "): pivot distance " << d.pivot_distance << " m, prime radius " << d.prime_radius << " m, base radius "
      << d.base_radius << " m; least convex profile radius " << std::setprecision(1) << d.min_convex_profile_rho * 1e3
      << " mm (pitch " << std::setprecision(2) << d.min_convex_pitch_rho / d.roller_radius << " x the roller)\n"
      << std::setprecision(4);
  out << "  gears: " << problems::gear_train_summary(cam.machine.gears) << "\n";
  out << "  simulation: crank error " << std::scientific << std::setprecision(2) << sim.max_crank_error_deg << std::fixed
      << " deg, phase " << sim.phase_shift_percent << " %, outside +-1 SD " << outside << ", shaft clearance "
      << std::setprecision(4) << sim.shaft_clearance_m << " m\n";
  if (doc.contains("safety")) {
    const json& s = doc["safety"];
    const json& t = s["tolerance"];
    out << std::setprecision(2) << "  safety: reach margin " << 1000 * s["motion"]["reach_margin_m"].get<double>()
        << " mm at every instant; within +-" << 1000 * t["length_m"].get<double>() << " mm: worst machine "
        << 1000 * t["linearized_worst"]["reach_margin_m"].get<double>() << " mm (linearized), "
        << t["monte_carlo"]["overreaching"].get<int>() << " of " << t["machines"].get<int>()
        << " machines overreach; hip window +-" << 1000 * s["hip_window"]["box_half_width_m"].get<double>() << " mm\n";
  }
  if (doc.contains("dynamics")) {
    const json& y = doc["dynamics"];
    out << std::setprecision(2) << "  dynamics (" << y["patient_mass_kg"].get<double>() << " kg, " << y["cycle_time_s"].get<double>()
        << " s): input " << y["input_torque_nm"]["min"].get<double>() << " to " << y["input_torque_nm"]["max"].get<double>()
        << " N m, " << y["input_power_w"]["min"].get<double>() << " to " << y["input_power_w"]["max"].get<double>()
        << " W (both legs); spring preload " << y["spring"]["preload_nm"].get<double>() << " N m; contact force up to "
        << y["contact"]["max_force_n"].get<double>() << " N (synth dynamics for the rest)\n";
  }
  const json& m = doc["machine"];
  out << std::setprecision(3) << "  machine (one leg): footprint " << m["width_m"].get<double>() << " x "
      << m["height_m"].get<double>() << " m, cam largest radius " << m["cam_max_radius_m"].get<double>()
      << " m, swept about the crank pivot within " << m["cam_swept_radius_m"].get<double>() << " m\n";
  return 0;
}

}  // namespace synth
