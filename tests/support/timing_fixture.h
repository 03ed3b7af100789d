#pragma once
// The timing stage on the shipped H = 1.75 m linkage (tests/data), as the
// cam stage reads it back.
#include <string>

#include "common/read_file.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_json.h"
#include "problems/timing/timing_map.h"
#include "synth/commands/timing_command.h"

namespace synth {

inline problems::TimingDocument fixture_timing() {
  const std::string path = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";
  const std::string text = read_text_file(path, "fixture");
  const problems::TimingContext ctx = timing_context_from_linkage(text, path, "", nullptr);
  const problems::TimingMap map = problems::timing_map(ctx.linkage, ctx.targets);
  const problems::TimingResult t = problems::fit_timing(ctx, map, problems::TimingOptions{});
  const problems::FollowerResult f = problems::fit_follower(ctx, t, problems::FollowerOptions{});
  problems::TimingDocument doc;
  doc.context = ctx;
  doc.direction = map.direction;
  doc.theta_ref = map.theta_ref;
  doc.map_theta = map.theta;
  doc.timing = t.fit.function;
  doc.follower = f.fit.fit.function;
  doc.shift_deg = f.shift_deg;
  doc.rotation_deg = f.rotation_deg;
  return doc;
}

}  // namespace synth
