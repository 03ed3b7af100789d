#pragma once
// Designs carried across leg proportions. Where two patients' legs differ
// in proportion (thigh / shank), their problems are not similar, but
// neighbouring proportions have neighbouring optima: a design of one leg,
// scaled to the other's length, is walked through the legs between them
// (problems/linkage/design_continuation.h), every step a local solve with every
// constraint and the cam's, and the result judged by the exact stages.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "trainer/pipeline.h"

namespace synth {

// The design for `config` carried from `from_designs` (designs of
// `from_spec`, a leg of other proportions with the configuration otherwise
// the same; best first): each scaled to this leg's length (thigh + shank)
// and walked to this leg, thigh and shank moved together, every step Eq.
// 2.16 (for the sum objective reweighted towards J); the walks that arrive
// within 10 % of the best walk are polished as the search polishes its
// designs (sum objective) and judged by the exact stages, best first, as
// synth design judges the search's design; the first that passes is the
// design. Nullopt when this problem is not from_spec's for another leg,
// the objective is the joints' (the walks follow the path objectives), or
// no walk arrives at a design that passes every check: the caller searches.
std::optional<DesignRun> design_across_proportions(const problems::SynthesisSpec& from_spec,
                                                   const std::vector<problems::LinkageState>& from_designs,
                                                   const DesignConfig& config, std::ostream& err);

}  // namespace synth
