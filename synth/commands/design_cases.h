#pragma once
// Whole designs of many patients, run in parallel: the body of `synth sweep
// heights` and `synth sweep patients`.
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "synth/commands/design_command.h"
#include "trainer/design_case.h"

namespace synth {

// Every --jobs (the sweeps, the trade-off) is a whole number of threads in
// [1, kMaxJobs]: more threads than any machine has cores, and not so many
// that starting them fails.
constexpr int kMaxJobs = 1024;
void require_jobs(int jobs);

// The sweep_row of each of `cases` (a slice of `grid`), in order, with
// `jobs` threads; progress on `err` unless quiet. Unless `independent`,
// each leg proportion's middle patient of the whole grid is searched and
// scaled to the others, every copy judged by the exact stages
// (trainer/sweep_similar.h). A design that fails a check is its row's
// failure; an InputError of the configuration (not of the patient) is
// thrown after the loop, the first case's first.
std::vector<nlohmann::json> design_cases(const std::vector<DesignCase>& grid, const std::vector<DesignCase>& cases,
                                         const DesignConfig& base, int jobs, bool independent, bool quiet, std::ostream& err);

// InputErrors caught inside a parallel loop, one slot per case; after the
// loop the first case's is rethrown, so the error does not depend on the
// threads' order.
class CaseInputErrors {
 public:
  explicit CaseInputErrors(size_t cases) : errors_(cases) {}
  void set(size_t i, const InputError& e) { errors_[i] = e; }
  void rethrow_first() const {
    for (const std::optional<InputError>& e : errors_) {
      if (e) throw *e;
    }
  }

 private:
  std::vector<std::optional<InputError>> errors_;
};

}  // namespace synth
