#pragma once
// JSON form of the timing stage (fields documented in README.md).
#include <nlohmann/json.hpp>

#include "geometry/function_basis.h"
#include "problems/follower_profile.h"
#include "problems/gear_train.h"
#include "problems/timing_function.h"

namespace synth::problems {

// {"basis", "degree", "domain_deg": [x0, x1], "slope", "coefficients"}.
nlohmann::json function_to_json(const geometry::FittedFunction& f);
// Inverse of function_to_json; throws synth::InputError naming the field.
geometry::FittedFunction function_from_json(const nlohmann::json& j, const std::string& where);

nlohmann::json timing_to_json(const TimingResult& t, const TimingOptions& o);
nlohmann::json follower_to_json(const FollowerResult& f, const FollowerOptions& o);
nlohmann::json gears_to_json(const std::vector<GearOption>& gears);

}  // namespace synth::problems
