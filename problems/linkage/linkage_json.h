#pragma once
// JSON form of linkages and synthesized designs (degrees at this edge only).
#include <nlohmann/json.hpp>

#include "geometry/fourbar.h"
#include "problems/linkage/path_synthesis_search.h"

namespace synth::problems {

nlohmann::json linkage_to_json(const geometry::FourBar& fb);
// Inverse of linkage_to_json; throws synth::InputError naming the field.
geometry::FourBar linkage_from_json(const nlohmann::json& j, const std::string& where);

// The linkage and a crank angle (rad) as a document records them (lengths
// to 1e-12 m, angles in degrees to 1e-12): what a stage that reads the
// document back gets, so that a stage handed the design directly computes
// what it computes from the file, bit for bit.
geometry::FourBar recorded_linkage(const geometry::FourBar& fb);
double recorded_crank_angle(double theta);

// The whole result of `synth linkage` (fields documented in docs/stages.md).
nlohmann::json design_to_json(const SynthesisSpec& spec, const SearchResult& result);

}  // namespace synth::problems
