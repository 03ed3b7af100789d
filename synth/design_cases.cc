#include "synth/design_cases.h"

#include <omp.h>

#include <iostream>
#include <sstream>

#include "synth/sweep_command.h"

namespace synth {

using nlohmann::json;

std::vector<json> design_cases(const std::vector<DesignCase>& cases, const DesignConfig& base, int jobs, bool quiet,
                               std::ostream& err) {
  std::vector<json> rows(cases.size());
  CaseInputErrors bad_input(cases.size());  // the configuration's fault, not the patient's
  int done = 0;
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < static_cast<long>(cases.size()); ++i) {
    const DesignCase& c = cases[static_cast<size_t>(i)];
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
    std::ostringstream quiet_log;
    try {
      const DesignRun run = run_pipeline(config, quiet_log);
      rows[static_cast<size_t>(i)] = sweep_row(c.height, c.thigh, c.shank, &run, "");
    } catch (const InfeasibleError& e) {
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
  return rows;
}

}  // namespace synth
