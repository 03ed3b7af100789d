#pragma once
// Shards of a grid run (--shard K/N: the K-th of N interleaved slices) and
// the check that a set of shard files is one complete run.
#include <string>
#include <utility>
#include <vector>

namespace synth {

struct Shard {
  int k = 1, n = 1;
  bool whole() const { return n == 1; }
  template <typename T>
  std::vector<T> slice(const std::vector<T>& all) const {
    std::vector<T> mine;
    for (size_t i = static_cast<size_t>(k) - 1; i < all.size(); i += static_cast<size_t>(n)) mine.push_back(all[i]);
    return mine;
  }
};

// "K/N" with whole numbers 1 <= K <= N <= 100000; InputError naming `where` otherwise.
Shard parse_shard(const std::string& text, const std::string& where);

// Collects the labels of shard files: each K of one N exactly once.
// `merge` of shard tables (sweep merge, tradeoff merge).
struct MergeOptions {
  std::vector<std::string> inputs;
  std::string output_file, csv_file, report_file;
  bool json_stdout = false;
  bool quiet = false;  // merge prints no progress; accepted like every command's -q
};

class ShardSet {
 public:
  // InputError naming "file: input.shard" if the label is of another N or seen before.
  void add(const std::string& file, const std::string& label, const std::string& producer);
  // InputError naming the first missing shard.
  void require_complete() const;

 private:
  int n_ = 0;
  std::vector<std::string> file_of_;  // the file of each K
};

}  // namespace synth
