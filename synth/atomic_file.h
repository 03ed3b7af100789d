#pragma once
#include <string>

namespace synth {
// Writes `text` to `path` through a temporary file in the same folder and a
// rename, so a reader never sees a partial file. Throws InputError on failure.
void write_file_atomically(const std::string& path, const std::string& text);
}  // namespace synth
