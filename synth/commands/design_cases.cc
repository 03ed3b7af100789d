#include "synth/commands/design_cases.h"

#include <optional>

#include "trainer/sweep_similar.h"

#include <omp.h>

#include <iostream>
#include <sstream>

#include "synth/commands/sweep_command.h"

namespace synth {

using nlohmann::json;

namespace {

DesignConfig case_config(const DesignConfig& base, const DesignCase& c) {
  DesignConfig config = base;
  if (c.measured) {
    config.linkage.height_m.reset();
    config.linkage.thigh_m = c.thigh;
    config.linkage.shank_m = c.shank;
    config.origin["linkage.thigh_m"] = c.thigh_origin;
    config.origin["linkage.shank_m"] = c.shank_origin;
  } else {
    config.linkage.height_m = c.height;
    config.origin["linkage.height_m"] = c.height_origin;
  }
  return config;
}

}  // namespace

void require_jobs(int jobs) {
  if (jobs < 1 || jobs > kMaxJobs) throw InputError("--jobs", std::to_string(jobs), "must be in [1, " + std::to_string(kMaxJobs) + "]");
}

std::vector<json> design_cases(const std::vector<DesignCase>& grid, const std::vector<DesignCase>& cases, const DesignConfig& base,
                               int jobs, bool independent, bool quiet, std::ostream& err) {
  std::vector<json> rows(cases.size());
  CaseInputErrors bad_input(cases.size());  // the configuration's fault, not the patient's
  int done = 0;
  std::optional<SweepAnchors> anchors;
  if (!independent && !cases.empty()) {
    if (!quiet) err << "  designing the anchor of each leg proportion (the grid's middle patient)\n";
    anchors.emplace(grid, cases, [&](const DesignCase& c) { return case_config(base, c); }, jobs);
  }
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < static_cast<long>(cases.size()); ++i) {
    const DesignCase& c = cases[static_cast<size_t>(i)];
    const DesignConfig config = case_config(base, c);
    std::ostringstream quiet_log;
    try {
      const DesignRun run = anchors ? anchors->design(c, config, quiet_log) : run_pipeline(config, quiet_log);
      const bool passed = run.outcome.solved();
      rows[static_cast<size_t>(i)] = sweep_row(c.height, c.thigh, c.shank, passed ? &run : nullptr, run.outcome.reason);
    } catch (const InfeasibleError& e) {  // a dead end no stage turned into its outcome: this row's, not the run's end
      rows[static_cast<size_t>(i)] = sweep_row(c.height, c.thigh, c.shank, nullptr, e.what());
    } catch (const InputError& e) {
      // A patient the linkage stage refuses is this row's failure; any other bad value is the sweep's.
      const auto names = [&e](const std::string& origin) { return e.field().rfind(origin, 0) == 0; };
      const bool patient = names(c.height_origin) || names(c.thigh_origin) || names(c.shank_origin);
      if (!patient) bad_input.set(static_cast<size_t>(i), e);
      rows[static_cast<size_t>(i)] = sweep_row(c.height, c.thigh, c.shank, nullptr, std::string("input: ") + e.what());
    }
#pragma omp critical
    {
      ++done;
      if (!quiet) err << "  " << done << "/" << cases.size() << (c.id.empty() ? "" : " " + c.id) << " H = " << c.height << " m\n";
    }
  }
  bad_input.rethrow_first();
  if (anchors && !quiet) {
    err << "  designs: " << anchors->scaled() << " scaled from their anchor and re-checked, " << anchors->continued()
        << " carried across leg proportions from the root, " << anchors->searched() << " searched\n";
  }
  return rows;
}

}  // namespace synth
