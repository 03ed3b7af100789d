#pragma once
namespace synth::data {
// data/normative_gait_young.json, embedded at build time.
const char* default_gait_json();
}  // namespace synth::data
