#pragma once
// Whole-file read for user inputs; a missing, unreadable or oversized file,
// or a folder, is an InputError naming the option that gave it.
#include <sys/stat.h>

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "common/input_error.h"

namespace synth {

// Any input document (a configuration, a gait table, a shard) is at most
// kMaxInputBytes; a recording (the largest synth writes, 10^7 samples, is
// 2.3 GB of CSV) at most kMaxRecordingBytes.
constexpr size_t kMaxInputBytes = size_t{256} << 20;
constexpr size_t kMaxRecordingBytes = size_t{3} << 30;

// Spreadsheets write a UTF-8 byte-order mark before a CSV's header.
inline size_t utf8_bom_size(std::string_view text) { return text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0; }

inline std::string without_utf8_bom(const std::string& text) { return text.substr(utf8_bom_size(text)); }

// Read in blocks up to `max_bytes`, so an endless device or a FIFO that
// never closes ends in a clear error, not in exhausted memory.
inline std::string read_text_file(const std::string& path, const std::string& option, size_t max_bytes = kMaxInputBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw InputError(option, path, "is a directory, not a file");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(option, path, "cannot open file");
  std::string text;
  if (S_ISREG(st.st_mode) && static_cast<size_t>(st.st_size) <= max_bytes) text.reserve(st.st_size);
  char block[1 << 16];
  for (size_t n; (n = std::fread(block, 1, sizeof block, f.get())) > 0;) {
    if (text.size() + n > max_bytes) {
      throw InputError(option, path, "larger than " + std::to_string(max_bytes >> 20) + " MiB, the most synth reads");
    }
    text.append(block, n);
  }
  if (std::ferror(f.get())) throw InputError(option, path, "read failed");
  return text;
}

}  // namespace synth
