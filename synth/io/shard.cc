#include "synth/io/shard.h"

#include <cmath>

#include "common/input_error.h"
#include "common/number_list.h"

namespace synth {

Shard parse_shard(const std::string& text, const std::string& where) {
  const std::string expected = "K/N with whole numbers 1 <= K <= N <= 100000";
  const std::vector<double> v = parse_number_list(text, '/', 2, where, expected);
  if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || !(v[0] >= 1) || v[0] > v[1] || v[1] > 1e5) {
    throw InputError(where, text, "expected " + expected);
  }
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

void ShardSet::add(const std::string& file, const std::string& label, const std::string& producer) {
  const std::string at = file + ": input.shard";
  Shard s;
  try {
    s = parse_shard(label, at);
  } catch (const InputError&) {
    throw InputError(at, label, "expected K/N, as " + producer + " --shard writes it (a merged file cannot be merged again)");
  }
  const std::string name = std::to_string(s.k) + "/" + std::to_string(s.n);
  if (n_ == 0) {
    n_ = s.n;
    file_of_.assign(static_cast<size_t>(s.n), "");
  } else if (s.n != n_) {
    throw InputError(at, name, "is of a run cut into " + std::to_string(s.n) + " shards, the first file's into " + std::to_string(n_));
  }
  std::string& seen = file_of_[static_cast<size_t>(s.k - 1)];
  if (!seen.empty()) throw InputError(at, name, "is also the shard of " + seen);
  seen = file;
}

void ShardSet::require_complete() const {
  for (size_t k = 0; k < file_of_.size(); ++k) {
    if (file_of_[k].empty()) {
      throw InputError("FILES", "", "shard " + std::to_string(k + 1) + "/" + std::to_string(n_) + " is missing: merge every shard");
    }
  }
}

}  // namespace synth
