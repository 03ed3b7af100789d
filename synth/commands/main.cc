// synth command line (the only file that includes CLI11).
#include <CLI/CLI.hpp>

#include <iostream>

#include "common/input_error.h"
#include "common/message_text.h"
#include "common/number_text.h"
#include "problems/gait/ankle_trajectory.h"
#include "solvers/constrained_lsq.h"
#include "synth/io/interrupt_cleanup.h"
#include "synth/io/standard_streams.h"
#include "synth/commands/linkage_command.h"
#include "synth/commands/timing_command.h"
#include "synth/commands/cam_command.h"
#include "synth/commands/accel_command.h"
#include "synth/commands/kinematics_command.h"
#include "synth/commands/design_command.h"
#include "synth/commands/dynamics_command.h"
#include "synth/commands/sweep_command.h"
#include "synth/commands/tradeoff_command.h"
#include "synth/commands/unsolved_exit.h"
#include "synth/commands/adjustable_command.h"

namespace {

// A seed: a whole number in [0, 2^64 - 1] (CLI11 alone would clamp a
// larger one and wrap a negative one).
CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& v) {
        const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
        const std::string max = "18446744073709551615";
        const std::string d = digits ? v.substr(std::min(v.find_first_not_of('0'), v.size() - 1)) : v;
        const bool fits = digits && (d.size() < max.size() || (d.size() == max.size() && d <= max));
        return fits ? std::string() : "must be a whole number in [0, 18446744073709551615], got '" + v + "'";
      },
      "UINT64");
}

void add_linkage_command(CLI::App& app, synth::LinkageCommandOptions& o, std::string& objective,
                         std::string& backend) {
  CLI::App* c = app.add_subcommand("linkage", "Synthesize the four-bar whose coupler point carries the ankle");
  c->add_option("--height", o.height_m, "Patient height in m (0.5-2.5; default 1.75); thigh " + synth::number_text(synth::problems::kThighOverHeight) +
                    " H, shank " + synth::number_text(synth::problems::kShankOverHeight) + " H");
  c->add_option("--thigh", o.thigh_m, "Measured thigh length in m (with --shank, instead of --height)");
  c->add_option("--shank", o.shank_m, "Measured shank length in m (with --thigh)");
  c->add_option("--gait", o.gait_file, "Gait table, JSON (like data/normative_gait_young.json) or CSV with header");
  CLI::Option* points = c->add_option("--points", o.points_file, "Any target path instead of gait: CSV x,y per line, metres");
  c->add_flag("--open", o.open_path, "With --points: the path is open (visited in order within one crank turn)");
  c->add_option("--seed", o.seed, "Seed of the multistart search (integer >= 0)")->check(seed_validator())->capture_default_str();
  c->add_option("--starts", o.starts, "Random starts of the global search")->capture_default_str();
  c->add_option("--refine", o.refine, "Distinct designs refined with every constraint")->capture_default_str();
  c->add_option("--min-transmission", o.min_transmission_deg, "Transmission angle kept in [mu, 180 - mu], degrees")
      ->capture_default_str();
  // Leg conditions: a --points path has no leg.
  c->add_option("--band-sd", o.band_sd, "Hip and knee kept within mean +- K SD at every gait sample")
      ->capture_default_str()
      ->excludes(points);
  c->add_option("--knee-margin", o.knee_margin_deg, "Knee kept at least this far from full extension, degrees")
      ->capture_default_str()
      ->excludes(points);
  c->add_option("--reach-margin", o.reach_margin_m, "Ankle kept at least this far inside thigh + shank at every instant, m")
      ->capture_default_str()
      ->excludes(points);
  c->add_option("--pivot-region", o.pivot_region, "Fixed pivots: any | floor (0.05 m below the lowest target) | floor:CLEARANCE (m; negative: above it) | "
                "XMIN,XMAX,YMIN,YMAX (m, hip at origin)")
      ->capture_default_str();
  c->add_option("--max-size", o.max_size_m,
                "Bound on every link and on the fixed pivots' distance from the hip, m (default " +
                    synth::number_text(synth::kMaxSizeOverHeight) + " H; "
                "--points: 10x the path's diagonal, from its centre)");
  c->add_option("--max-lag-range", o.max_lag_range_deg,
                "Largest range of the crank's lag behind uniform timing, deg (the cam's follower amplitude; 0: free)")
      ->capture_default_str();
  c->add_option("--objective", objective,
                "distance (Eq. 2.16, mean squared distance) | sum (the sum of distances J) | joints (hip/knee z-scores)")
      ->check(CLI::IsMember({"distance", "sum", "joints"}))
      ->capture_default_str();
  c->add_option("--backend", backend, "Local solver for the constrained refinement: ceres | ipopt")
      ->check(CLI::IsMember({"ceres", "ipopt"}))
      ->capture_default_str();
  c->add_option("-o,--output", o.output_file, "Write the design as JSON to this file");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the summary");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_timing_command(CLI::App& app, synth::TimingCommandOptions& o) {
  CLI::App* c = app.add_subcommand("timing", "Timing function, follower compensation profile and gear train of a linkage");
  c->add_option("--linkage", o.linkage_file, "JSON written by synth linkage")->required();
  c->add_option("--gait", o.gait_file, "Gait table (overrides the one recorded in the linkage file)");
  auto* degree = c->add_option("--degree", o.degree, "Degree of the timing fit (overrides the selection)");
  c->add_option("--degree-range", o.degree_range, "Degrees tried for the timing fit, A:B (default 5:20)")
      ->excludes(degree);
  c->add_option("--follower-degree", o.follower_degree, "Degree of the follower fit (overrides the selection)");
  c->add_option("--follower-degree-range", o.follower_degree_range, "Degrees tried for the follower fit, A:B (default 5:20)");
  c->add_option("--continuity", o.continuity, "Derivatives equal across the cycle seam: 1 | 2 | 3")
      ->check(CLI::IsMember({1, 2, 3}))
      ->capture_default_str();
  c->add_option("--crank-angles", o.crank_angles,
                "matched (closest points in order, §3.3) | design (the angles the linkage was synthesized with)")
      ->check(CLI::IsMember({"matched", "design"}))
      ->capture_default_str();
  c->add_option("--basis", o.basis, "polynomial (Chebyshev) | fourier (periodic, for y(x) - x)")
      ->check(CLI::IsMember({"polynomial", "fourier"}))
      ->capture_default_str();
  c->add_option("--p0-slope", o.p0_slope, "Follower slope P0' at both ends of the cycle (deg/deg)")->capture_default_str();
  c->add_option("--pin-start-weight", o.pin_start_weight,
                "Also fit the follower with this weight on the gait-start sample, and report the price (0: off)")
      ->capture_default_str();
  c->add_option("-o,--output", o.output_file, "Write the result as JSON to this file");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the summary");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_cam_command(CLI::App& app, synth::CamCommandOptions& o) {
  CLI::App* c = app.add_subcommand("cam", "Smallest cam for a timing result under a pressure-angle limit");
  c->add_option("--timing", o.timing_file, "JSON written by synth timing")->required();
  c->add_option_function<std::string>(
       "--alpha-max", [&o](const std::string& v) { o.alpha_max_deg = synth::parse_alpha_max(v); },
       "Largest pressure angle, degrees, or auto: the smallest (to 0.1 deg) whose cam fits --max-pivot-distance")
      ->default_str("auto");
  c->add_option("--max-pivot-distance", o.max_pivot_distance_m, "Largest distance from the cam centre to the follower pivot, m")
      ->capture_default_str();
  c->add_option("--direction", o.direction, "Cam rotation relative to the carrier: cw | ccw")
      ->check(CLI::IsMember({"cw", "ccw"}))
      ->capture_default_str();
  c->add_option("--follower-length", o.follower_length_m, "Follower arm length L (pivot to roller centre), m")
      ->capture_default_str();
  c->add_option("--roller-ratio", o.roller_ratio, "Roller radius over L")->capture_default_str();
  c->add_option("--objective", o.objective, "prime-radius | pivot-distance")
      ->check(CLI::IsMember({"prime-radius", "pivot-distance"}))
      ->capture_default_str();
  c->add_option("--profile", o.profile,
                "Displacement the cam makes: timing (psi = x - Y(x), the crank follows Y) | refit (the follower fit)")
      ->check(CLI::IsMember({"timing", "refit"}))
      ->capture_default_str();
  c->add_flag("--allow-undercut", o.allow_undercut, "Drop the no-undercut condition");
  c->add_option("--min-pitch-radius-ratio", o.min_pitch_radius_ratio,
                "Least convex pitch radius of curvature over the roller radius, in (1, 10] (practice: 2-3; --allow-undercut drops it)")
      ->capture_default_str();
  c->add_option("--shaft-radius", o.shaft_radius_m, "Radius of the main input shaft on the carrier axis, m")
      ->capture_default_str();
  c->add_option("--gear-module", o.gear_module_mm,
                "Module of the planetary gears, mm (ISO 54 first choice: 1, 1.25, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10)")
      ->capture_default_str();
  c->add_option("--samples", o.samples, "Cam angles sampled (re-checked on 10x as many)")->capture_default_str();
  c->add_flag("!--no-cross-check", o.cross_check, "Skip the Ipopt cross-check of the exact optimum");
  c->add_option("--dxf", o.dxf_file, "Write the drawing (profile, pitch curve, base circle, pivots) as DXF, mm");
  c->add_option("--csv", o.csv_file, "Write the profile points as CSV, mm");
  c->add_option("-o,--output", o.output_file, "Write the result as JSON to this file");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the summary");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

// `merge` under a shardable command: FILES, -o, --csv, --report, --json, -q.
void add_merge_subcommand(CLI::App* parent, const std::string& help, const std::string& table, synth::MergeOptions& m) {
  CLI::App* mg = parent->add_subcommand("merge", help);
  mg->add_option("FILES", m.inputs, "Shard tables (JSON)")->required();
  mg->add_option("-o,--output", m.output_file, "Write the merged table as JSON");
  mg->add_option("--csv", m.csv_file, "Write " + table + " as CSV");
  mg->add_option("--report", m.report_file, "Write the HTML report of " + table);
  mg->add_flag("--json", m.json_stdout, "Print the JSON on stdout instead of the table");
  mg->add_flag("-q,--quiet", m.quiet, "No progress on stderr (merge prints none)");
}

// What a grid run's options say of it: its merge command, what -o and
// --csv write, what --report plots.
struct GridRunHelp {
  std::string merge, json_table, csv_table, report_plots;
};

// The options every grid of whole designs shares (sweep heights, tradeoff):
// the configuration, the parallel and sharded run, the outputs.
template <typename Options>
void add_grid_run_options(CLI::App* c, Options& o, const GridRunHelp& help) {
  c->add_option("--config", o.config_file, "Design configuration JSON (as synth design)");
  c->add_option("--set", o.settings, "Override one design option: section.key=value (repeatable)");
  c->add_option("--jobs", o.jobs, "Designs run in parallel (OpenMP threads)")->capture_default_str();
  c->add_option("--shard", o.shard, "Run the K-th of N interleaved slices: K/N (join them with " + help.merge + ")")
      ->capture_default_str();
  c->add_option("-o,--output", o.output_file, "Write " + help.json_table + " as JSON");
  c->add_option("--csv", o.csv_file, "Write " + help.csv_table + " as CSV");
  c->add_option("--report", o.report_file, "Write a self-contained HTML page plotting " + help.report_plots);
  c->add_flag("--json", o.json_stdout, "Print the JSON on stdout instead of the table");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_sweep_command(CLI::App& app, synth::SweepPressureOptions& o, synth::SweepHeightsOptions& h,
                       synth::SweepPatientsOptions& p, synth::SweepMergeOptions& m) {
  CLI::App* sweep = app.add_subcommand("sweep", "Sweeps of a design parameter");
  sweep->require_subcommand(1);
  CLI::App* hs = sweep->add_subcommand("heights", "Whole designs over patient heights (and leg proportions)");
  hs->add_option("--from", h.from, "First height, m")->capture_default_str();
  hs->add_option("--to", h.to, "Last height, m")->capture_default_str();
  hs->add_option("--step", h.step, "Height step, m")->capture_default_str();
  hs->add_option("--thigh-ratio", h.thigh_ratio, "Thigh / H values A:B:STEP (default Winter's " + synth::number_text(synth::problems::kThighOverHeight) + ")");
  hs->add_option("--shank-ratio", h.shank_ratio, "Shank / H values A:B:STEP (default Winter's " + synth::number_text(synth::problems::kShankOverHeight) + ")");
  hs->add_flag("--independent", h.independent,
               "Search every design on its own (default: each leg proportion's middle height is searched and "
               "scaled to the others, every copy re-checked)");
  add_grid_run_options(hs, h, {"synth sweep merge", "the table", "the table",
                               "the key numbers against the swept variable"});
  CLI::App* ps = sweep->add_subcommand("patients", "Whole designs, one per patient of a CSV file (id, height_m or thigh_m and shank_m)");
  ps->add_option("FILE", p.patients_file, "Patients CSV: id,height_m or id,thigh_m,shank_m (at most 10000 rows)")->required();
  ps->add_flag("--independent", p.independent,
               "Search every design on its own (default: patients of one leg proportion share the search of its "
               "middle patient, scaled to each and re-checked)");
  ps->add_option("--family", p.family_file,
                 "A synth family JSON: each patient's size (the height interval holding it) and that size's settings "
                 "at the nearest height of its table, as columns");
  add_grid_run_options(ps, p, {"synth sweep merge", "the table", "the table", "the key numbers against the patients' heights"});
  add_merge_subcommand(sweep, "Join the JSON tables of sweep shards (heights or patients)", "the merged table", m);
  CLI::App* c = sweep->add_subcommand("pressure", "Smallest cam against the pressure-angle limit (Table 3.6)");
  c->add_option("--timing", o.timing_file, "JSON written by synth timing")->required();
  c->add_option("--alpha", o.alpha, "alpha_max values A:B:STEP, degrees")->capture_default_str();
  c->add_option("--direction", o.direction, "cw | ccw | both")
      ->check(CLI::IsMember({"cw", "ccw", "both"}))
      ->capture_default_str();
  c->add_option("--follower-length", o.follower_length_m, "Follower arm length L, m")->capture_default_str();
  c->add_option("--roller-ratio", o.roller_ratio, "Roller radius over L")->capture_default_str();
  c->add_option("--objective", o.objective, "prime-radius | pivot-distance")
      ->check(CLI::IsMember({"prime-radius", "pivot-distance"}))
      ->capture_default_str();
  c->add_option("--profile", o.profile, "timing | refit")->check(CLI::IsMember({"timing", "refit"}))->capture_default_str();
  c->add_flag("--allow-undercut", o.allow_undercut, "Drop the no-undercut condition");
  c->add_option("--min-pitch-radius-ratio", o.min_pitch_radius_ratio,
                "Least convex pitch radius of curvature over the roller radius, in (1, 10] (practice: 2-3; --allow-undercut drops it)")
      ->capture_default_str();
  c->add_flag("--unit-length", o.unit_length, "Lengths in units of L instead of metres");
  c->add_option("--samples", o.samples, "Cam angles sampled")->capture_default_str();
  c->add_option("-o,--output", o.output_file, "Write the rows as JSON to this file");
  c->add_option("--csv", o.csv_file, "Write the rows as CSV to this file");
  c->add_option("--report", o.report_file, "Write a self-contained HTML page plotting the cam against alpha_max");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the table");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_accel_command(CLI::App& app, synth::AccelCommandOptions& fwd, synth::AccelCommandOptions& inv) {
  CLI::App* accel = app.add_subcommand("accel", "Accelerometer kinematics of the pedalling limb (thesis TEST.M / KINET.M)");
  accel->require_subcommand(1);
  CLI::App* f = accel->add_subcommand("forward", "States in, the eight accelerometer readings out (CSV)");
  CLI::App* i = accel->add_subcommand("inverse", "Encoders and readings in, calf and thigh kinematics out (CSV)");
  for (auto [c, o] : {std::make_pair(f, &fwd), std::make_pair(i, &inv)}) {
    c->add_option("--input", o->input_file, "CSV with a header row (columns in docs/sensing.md)")->required();
    c->add_option("--preset", o->preset, "appendix (cm, g = 980, SPEC.md) | thesis (m, the demonstration setup)")
        ->check(CLI::IsMember({"appendix", "thesis"}));
    c->add_option("--params", o->params_file, "JSON: crank, pedal, calf, thigh, rc1, rc2, rt1, rt2, g");
    c->add_option("-o,--output", o->output_file, "Write the CSV here instead of stdout");
    c->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  }
  i->add_option("--omega-sign", inv.omega_sign, "Sign of omega (the readings give omega^2): positive | continuity")
      ->check(CLI::IsMember({"positive", "continuity"}))
      ->capture_default_str();
  inv.inverse = true;
}

void add_motion_options(CLI::App* c, synth::MotionOptions& m) {
  c->add_option("--hip", m.hip, "Hip position X,Y from the crank centre, m (static)")->capture_default_str();
  c->add_option("--crank-length", m.crank_length, "Crank length, m")->capture_default_str();
  c->add_option("--pedal-length", m.pedal_length, "Pedal spindle to foot joint, m (kept horizontal)")->capture_default_str();
  c->add_option("--calf-length", m.calf_length, "Calf length, m")->capture_default_str();
  c->add_option("--thigh-length", m.thigh_length, "Thigh length, m")->capture_default_str();
  c->add_option("--crank-speed", m.crank_speed, "Crank speed, rad/s (constant)")->capture_default_str();
}

void add_sensors_command(CLI::App& app, synth::SensorsCommandOptions& o) {
  CLI::App* c = app.add_subcommand("sensors", "Calf/thigh angle uncertainty from accelerometer precision over the pedal cycle");
  c->add_option("--preset", o.preset, "thesis (constant segment rates) | consistent (rates from the five-bar)")
      ->check(CLI::IsMember({"thesis", "consistent"}))
      ->capture_default_str();
  c->add_option("--precision", o.precision, "Accelerometer precision errors, percent, comma-separated")->capture_default_str();
  c->add_option("--separation", o.separation, "Accelerometer separations A:B:STEP, m")->capture_default_str();
  c->add_option("--segment", o.segment, "calf | thigh | both")->check(CLI::IsMember({"calf", "thigh", "both"}))->capture_default_str();
  c->add_option("--basis", o.basis, "Precision relative to each reading, or to full scale")
      ->check(CLI::IsMember({"relative", "full-scale"}))
      ->capture_default_str();
  c->add_option("--samples", o.samples, "Crank angles over the cycle")->capture_default_str();
  c->add_option("--monte-carlo", o.monte_carlo, "Monte Carlo draws per crank angle (0: none)")->capture_default_str();
  c->add_option("--seed", o.seed, "Seed of the Monte Carlo and of the placement multistart")
      ->check(seed_validator())
      ->capture_default_str();
  add_motion_options(c, o.motion);
  CLI::Option* optimize =
      c->add_flag("--optimize", o.optimize, "Also find the placement minimizing the worst-case error (largest precision given)");
  c->add_option("--joint-margin", o.joint_margin, "With --optimize: distance kept from both joints, m")
      ->capture_default_str()
      ->needs(optimize);
  c->add_option("--offset-band", o.offset_band, "With --optimize: allowed skin offsets MIN,MAX, m")
      ->capture_default_str()
      ->needs(optimize);
  c->add_option("--min-separation", o.min_separation, "With --optimize: smallest accelerometer separation, m")
      ->capture_default_str()
      ->needs(optimize);
  c->add_option("-o,--output", o.output_file, "Write the rows as JSON to this file");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the table");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_kinematics_commands(CLI::App& app, synth::KinematicsCommandOptions& k, synth::SimulateRecordingOptions& r) {
  CLI::App* c = app.add_subcommand("kinematics", "Limb kinematics per sample from an ergometer recording (CSV)");
  c->add_option("--recording", k.recording_file, "CSV: time_s, crank_counts|crank_deg, pedal_counts|pedal_deg, a_c1x..a_t2y")
      ->required();
  c->add_option("--preset", k.preset, "Accelerometer parameters: thesis (m, default) | appendix (cm)")
      ->check(CLI::IsMember({"appendix", "thesis"}));
  c->add_option("--params", k.params_file, "Accelerometer parameters as JSON (see synth accel)");
  c->add_option("--counts-per-rev", k.counts_per_rev, "Encoder counts per revolution")->capture_default_str();
  c->add_option("--window", k.half_window, "Differentiator: quadratic fit over +- this many seconds")->capture_default_str();
  c->add_flag("--fill-gaps", k.fill_gaps, "Interpolate over timestamp gaps and encoder jumps instead of refusing");
  c->add_option("-o,--output", k.output_file, "Write the kinematics here (.csv, or .json with a summary)");
  c->add_flag("--json", k.json_stdout, "Print JSON (summary and rows) on stdout");
  c->add_flag("-q,--quiet", k.quiet, "No summary on stderr");
  CLI::App* s = app.add_subcommand("simulate-recording", "Write a recording of the pedalling model, with noise and encoder counts");
  s->add_option("--preset", r.preset, "Motion: thesis | consistent")->check(CLI::IsMember({"thesis", "consistent"}))->capture_default_str();
  s->add_option("--separation", r.separation, "Accelerometer separation, m")->capture_default_str();
  s->add_option("--rate", r.rate, "Samples per second")->capture_default_str();
  s->add_option("--seconds", r.seconds, "Length of the recording, s")->capture_default_str();
  s->add_option("--noise", r.noise_percent, "Reading noise, percent of each reading (standard deviation)")->capture_default_str();
  s->add_option("--counts-per-rev", r.counts_per_rev, "Encoder counts per revolution")->capture_default_str();
  s->add_option("--seed", r.seed, "Noise seed")->check(seed_validator())->capture_default_str();
  add_motion_options(s, r.motion);
  s->add_option("-o,--output", r.output_file, "Write the CSV here instead of stdout");
  s->add_flag("-q,--quiet", r.quiet, "No progress on stderr");
}

void add_design_command(CLI::App& app, synth::DesignCommandOptions& o, synth::DesignShortcuts& s) {
  CLI::App* c = app.add_subcommand("design", "Patient to complete trainer: linkage, timing, gears, cam, simulation");
  c->add_option("--height", s.height, "Patient height, m (as synth linkage)");
  c->add_option("--thigh", s.thigh, "Measured thigh, m (with --shank)");
  c->add_option("--shank", s.shank, "Measured shank, m (with --thigh)");
  c->add_option("--gait", s.gait, "Gait table (JSON or CSV)");
  c->add_option("--config", o.config_file, "Configuration JSON (synth design --print-config writes the defaults)");
  c->add_option("--set", o.settings, "Override one option: section.key=value (repeatable), e.g. cam.alpha_max_deg=55");
  c->add_flag("--print-config", o.print_config, "Print the configuration (defaults, config file, --set) and stop");
  c->add_option("-o,--output", o.output_dir, "Directory for design.json")->capture_default_str();
  c->add_flag("--json", o.json_stdout, "Print design.json on stdout too");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_dynamics_command(CLI::App& app, synth::DynamicsCommandOptions& o) {
  CLI::App* c = app.add_subcommand("dynamics", "The designed machine as a drive: crank and input torque and power, pin loads, "
                                   "the cam's spring, contact force and stress");
  c->add_option("--design", o.design_file, "design.json written by synth design")->required();
  c->add_option("--set", o.settings, "Override one dynamics option: dynamics.key=value (repeatable), e.g. "
                "dynamics.cycle_time_s=1.2");
  c->add_option("-o,--output", o.output_file, "Write the dynamics document (JSON) to this file");
  c->add_option("--csv", o.csv_file, "Write the curves at every instant as CSV");
  c->add_flag("--json", o.json_stdout, "Print the JSON document on stdout instead of the summary");
}

void add_machine_range_options(CLI::App* c, synth::MachineRangeOptions& o) {
  c->add_option("--adjust", o.adjust, "none | a comma list of hip (the hip's place in the machine), crank (slotted crank), "
                "coupler-point (its distance and angle): set per height")
      ->capture_default_str();
  c->add_option("--nominal", o.nominal, "Height the machine is designed at, m (default: the middle of the range)");
  c->add_option("--config", o.config_file, "Design configuration JSON (as synth design)");
  c->add_option("--set", o.settings, "Override one design option: section.key=value (repeatable)");
  c->add_option("-o,--output", o.output_file, "Write the result as JSON to this file");
  c->add_option("--report", o.report_file, "Write a self-contained HTML page of the result (J / H, band margins and settings "
                "against height, the settings tables)");
  c->add_flag("--json", o.json_stdout, "Print the JSON on stdout instead of the table");
  c->add_flag("-q,--quiet", o.quiet, "No progress on stderr");
}

void add_adjustable_commands(CLI::App& app, synth::AdjustableOptions& a, synth::FamilyOptions& f) {
  CLI::App* c = app.add_subcommand("adjustable", "One machine and one cam for a range of heights, with per-height settings");
  c->add_option("--from", a.from, "Lowest height, m")->required();
  c->add_option("--to", a.to, "Highest height, m")->required();
  c->add_option("--step", a.step, "Height step, m")->capture_default_str();
  add_machine_range_options(c, a);
  CLI::App* fc = app.add_subcommand("family", "The fewest machine sizes serving a range of heights at 1 cm steps");
  fc->add_option("--from", f.from, "Lowest height, m")->capture_default_str();
  fc->add_option("--to", f.to, "Highest height, m")->capture_default_str();
  add_machine_range_options(fc, f);
}

void add_tradeoff_command(CLI::App& app, synth::TradeoffOptions& o, synth::TradeoffMergeOptions& m) {
  CLI::App* c = app.add_subcommand("tradeoff", "Path fit against the cam: whole designs over pressure-angle limits and cam size bounds");
  c->require_subcommand(0, 1);
  c->add_option("--height", o.patient.height, "Patient height, m (as synth design)");
  c->add_option("--thigh", o.patient.thigh, "Measured thigh, m (with --shank)");
  c->add_option("--shank", o.patient.shank, "Measured shank, m (with --thigh)");
  c->add_option("--alpha", o.alphas, "Pressure-angle limits, deg, comma-separated")->capture_default_str();
  c->add_option("--size-bounds", o.size_bounds,
                "Cam size bounds PIVOT[/BASE], m, comma-separated (no BASE: PIVOT x 0.086/0.291, the built cam's)")
      ->capture_default_str();
  add_grid_run_options(c, o, {"synth tradeoff merge", "the table (cells, front, published designs)",
                              "the front (a shard: its cells)", "the front"});
  add_merge_subcommand(c, "Join the JSON tables of tradeoff shards and make their front", "the front", m);
}

// An option given with an empty value (-o '') is an error, not "not given".
// What every option's value must be, whatever its own check: not empty,
// UTF-8 text (it may end up in a JSON document or a message), and, for a
// number, decimal (CLI11 alone takes 0x10, 0b101 and 0o17).
void refuse_bad_values(const CLI::App* app) {
  for (const CLI::Option* opt : app->get_options()) {
    if (opt->count() == 0 || opt->get_expected_min() == 0) continue;
    const std::string name = opt->get_snames().empty() ? opt->get_name() : "-" + opt->get_snames().front();
    const std::string type = opt->get_type_name();
    const bool number = type == "FLOAT" || type == "INT" || type == "UINT" || type == "UINT64";
    for (const std::string& v : opt->results()) {
      if (v.empty()) throw synth::InputError(name, "''", "must not be empty");
      if (!synth::is_utf8(v)) throw synth::InputError(name, v, "is not UTF-8 text (a name or value in another encoding?)");
      const size_t digits = v.find_first_not_of("+-");
      if (number && digits != std::string::npos && v.compare(digits, 1, "0") == 0 && v.size() > digits + 1 &&
          std::string("xXbBoO").find(v[digits + 1]) != std::string::npos) {
        throw synth::InputError(name, v, "must be a decimal number");
      }
    }
  }
  for (const CLI::App* sub : app->get_subcommands()) refuse_bad_values(sub);
}

// The first words of the command line must name a command (and, under
// sweep and accel, a subcommand): CLI11 alone says only "A subcommand is
// required" for a misspelt one.
void refuse_unknown_commands(CLI::App& app, int argc, char** argv) {
  CLI::App* cur = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    std::vector<CLI::App*> subs = cur->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty() || word.empty() || word[0] == '-') return;
    CLI::App* next = nullptr;
    std::string names;
    for (CLI::App* s : subs) {
      if (s->get_name() == word) next = s;
      names += (names.empty() ? "" : ", ") + s->get_name();
    }
    if (!next) {
      const std::string where = cur == &app ? "command" : cur->get_name() + " subcommand";
      throw synth::InputError(where, word, "unknown: expected one of " + names);
    }
    cur = next;
  }
}

// The command line parsed and run: its exit status.
int run_synth(int argc, char** argv) {
  CLI::App app{"synth: design optimization and synthesis of gait trainers"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SYNTH_VERSION);
  synth::LinkageCommandOptions linkage;
  std::string objective = "distance", backend = "ceres";
  add_linkage_command(app, linkage, objective, backend);
  synth::TimingCommandOptions timing;
  add_timing_command(app, timing);
  synth::CamCommandOptions cam;
  add_cam_command(app, cam);
  synth::SweepPressureOptions sweep;
  synth::SweepHeightsOptions sweep_heights;
  synth::SweepPatientsOptions sweep_patients;
  synth::SweepMergeOptions sweep_merge;
  add_sweep_command(app, sweep, sweep_heights, sweep_patients, sweep_merge);
  synth::AccelCommandOptions accel_forward, accel_inverse;
  add_accel_command(app, accel_forward, accel_inverse);
  synth::SensorsCommandOptions sensors;
  add_sensors_command(app, sensors);
  synth::KinematicsCommandOptions kinematics;
  synth::SimulateRecordingOptions simulate;
  add_kinematics_commands(app, kinematics, simulate);
  synth::DesignCommandOptions design;
  synth::DesignShortcuts design_shortcuts;
  add_design_command(app, design, design_shortcuts);
  synth::DynamicsCommandOptions dynamics;
  add_dynamics_command(app, dynamics);
  synth::TradeoffOptions tradeoff;
  synth::TradeoffMergeOptions tradeoff_merge;
  add_tradeoff_command(app, tradeoff, tradeoff_merge);
  synth::AdjustableOptions adjustable;
  synth::FamilyOptions family;
  add_adjustable_commands(app, adjustable, family);
  synth::install_interrupt_cleanup();
  synth::solvers::quiet_solver_logging(argv[0]);
  try {
    refuse_unknown_commands(app, argc, argv);
    app.parse(argc, argv);
    refuse_bad_values(&app);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "synth: " << synth::printable(e.what(), 4000) << "\n";
    return 2;
  } catch (const synth::InputError& e) {  // from an option's own parser (--alpha-max)
    std::cerr << "synth: " << e.what() << "\n";
    return 2;
  }
  try {
    if (app.got_subcommand("linkage")) {
      linkage.objective = objective == "joints" ? synth::problems::Objective::kJoints
                          : objective == "sum"  ? synth::problems::Objective::kSum
                                                : synth::problems::Objective::kDistance;
      linkage.backend = backend == "ipopt" ? synth::solvers::Backend::kIpopt : synth::solvers::Backend::kCeres;
      return synth::run_linkage(linkage, std::cout, std::cerr);
    }
    if (app.got_subcommand("timing")) return synth::run_timing(timing, std::cout, std::cerr);
    if (app.got_subcommand("cam")) return synth::run_cam(cam, std::cout, std::cerr);
    if (app.got_subcommand("sweep")) {
      CLI::App* s = app.get_subcommand("sweep");
      if (s->got_subcommand("heights")) return synth::run_sweep_heights(sweep_heights, std::cout, std::cerr);
      if (s->got_subcommand("patients")) return synth::run_sweep_patients(sweep_patients, std::cout, std::cerr);
      if (s->got_subcommand("merge")) return synth::run_sweep_merge(sweep_merge, std::cout, std::cerr);
      return synth::run_sweep_pressure(sweep, std::cout, std::cerr);
    }
    if (app.got_subcommand("accel")) {
      const bool inverse = app.get_subcommand("accel")->got_subcommand("inverse");
      return synth::run_accel(inverse ? accel_inverse : accel_forward, std::cout, std::cerr);
    }
    if (app.got_subcommand("sensors")) return synth::run_sensors(sensors, std::cout, std::cerr);
    if (app.got_subcommand("design")) {
      design.shortcuts = synth::shortcut_settings(design_shortcuts);
      return synth::run_design(design, std::cout, std::cerr);
    }
    if (app.got_subcommand("dynamics")) return synth::run_dynamics(dynamics, std::cout, std::cerr);
    if (app.got_subcommand("tradeoff")) {
      CLI::App* t = app.get_subcommand("tradeoff");
      if (!t->got_subcommand("merge")) return synth::run_tradeoff(tradeoff, std::cout, std::cerr);
      for (const CLI::Option* opt : t->get_options()) {
        if (opt->count() > 0) throw synth::InputError(opt->get_name(), "", "is an option of synth tradeoff, not of tradeoff merge: give it after merge or drop it");
      }
      return synth::run_tradeoff_merge(tradeoff_merge, std::cout, std::cerr);
    }
    if (app.got_subcommand("adjustable")) return synth::run_adjustable(adjustable, std::cout, std::cerr);
    if (app.got_subcommand("family")) return synth::run_family(family, std::cout, std::cerr);
    if (app.got_subcommand("kinematics")) return synth::run_kinematics(kinematics, std::cout, std::cerr);
    if (app.got_subcommand("simulate-recording")) return synth::run_simulate_recording(simulate, std::cout, std::cerr);
  } catch (const synth::InputError& e) {
    std::cerr << "synth: " << e.what() << "\n";
    return 2;
  } catch (const synth::InfeasibleError& e) {
    // The commands return their outcomes (unsolved_exit); a dead end deep in
    // a model that no stage turned into one still ends as "no solution".
    return synth::unsolved_exit(synth::Outcome::infeasible(e.what()), std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "synth: internal error: " << synth::printable(e.what(), 4000) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  synth::guard_standard_streams();
  const int status = run_synth(argc, argv);
  const std::string lost = synth::stdout_failure();
  if (lost.empty()) return status;
  std::cerr << "synth: stdout: " << lost << ": the output is lost\n";
  return status == 0 ? 2 : status;
}
