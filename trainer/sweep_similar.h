#pragma once
// Sweeps by similarity: where a patient's synthesis problem is an anchor
// patient's scaled about the hip (the same leg proportions, every bound
// relative; problems/linkage/similar_design.h), the anchor's design scaled to the
// patient is the patient's, and only the exact stages are run on it
// (linkage checks, timing, cam, simulation, as run_pipeline does from its
// linkage stage on). A design that is not similar, or whose copy fails a
// check, is searched on its own.
#include <atomic>
#include <exception>
#include <functional>
#include <iosfwd>
#include <optional>
#include <vector>

#include "trainer/design_case.h"
#include "trainer/pipeline.h"

namespace synth {

enum class SimilarOutcome {
  kAnchor,      // the anchor's own design
  kScaled,      // the anchor's design scaled, every check passed
  kNotSimilar,  // the problem is not the anchor's scaled: searched
  kFailedCheck  // the scaled copy failed a check: searched
};

// The design for `config` from `anchor` (a design of run_pipeline): the
// scaled copy judged by the exact stages, else run_pipeline's own search
// (its outcome, or the InputError it throws for `config`).
DesignRun design_from_anchor(const DesignRun& anchor, const DesignConfig& config, std::ostream& err,
                             SimilarOutcome* outcome = nullptr);


// The anchors of a sweep: patients with the same leg proportions (thigh /
// H, shank / H) form a class, and the class's middle patient of the WHOLE
// grid is its anchor (so every shard of the grid has the same anchors and
// the same rows). The root, the anchor of the class nearest the grid's mean
// proportions, is searched (its J polished further than the search does);
// every other anchor is carried from the root across leg proportions
// (design_across_proportions), or searched where that misses.
class SweepAnchors {
 public:
  // `grid`: every patient of the sweep; `mine`: the ones this run designs
  // (only their classes' anchors, and the root, are designed); `config_of`:
  // a patient's configuration. The root is designed first, then the other
  // anchors in parallel with `jobs` threads.
  SweepAnchors(const std::vector<DesignCase>& grid, const std::vector<DesignCase>& mine,
               const std::function<DesignConfig(const DesignCase&)>& config_of, int jobs);
  // The patient's design (`config` is config_of(p)), as run_pipeline
  // would return it (or throw).
  DesignRun design(const DesignCase& p, const DesignConfig& config, std::ostream& err) const;
  // Designs scaled from an anchor, anchors carried from the root, and
  // designs searched (the searched anchors included).
  int scaled() const { return scaled_; }
  int continued() const { return continued_; }
  int searched() const { return searched_; }

 private:
  struct Anchor {
    DesignCase patient;
    std::optional<DesignRun> run;
    std::exception_ptr error;
    bool continued;  // carried from the root across leg proportions
  };
  const Anchor* anchor_of(const DesignCase& p) const;
  std::vector<Anchor> anchors_;
  mutable std::atomic<int> scaled_{0}, continued_{0}, searched_{0};
};

}  // namespace synth
