#pragma once
// The stage commands' flags for the stage options the library names by key.
#include <string>

#include "common/input_error.h"

namespace synth {

// An error naming an option of a stage (`section`: linkage, timing, cam) by
// its key ("degree"), renamed to the stage command's flag ("--degree"), and
// the options its reason refers to (`thigh_m`) likewise; any other error as
// it is.
InputError named_as_flag(const InputError& e, const std::string& section);

}  // namespace synth
