#pragma once
// splitmix64: a fixed, portable stream so that a seed means the same
// result everywhere (the standard distributions are not specified bit for bit).
#include <cmath>
#include <cstdint>

namespace synth {

class SplitMixRng {
 public:
  explicit SplitMixRng(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

 private:
  uint64_t s_;
};

}  // namespace synth
