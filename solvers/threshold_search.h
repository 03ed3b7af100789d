#pragma once
// Bisection for the first integer at which a monotone predicate turns true
// (header-only: the callers pass lambdas).

namespace synth::solvers {

// Smallest k in [lo, hi] with pred(k), for pred false below some k and true
// from there on; hi + 1 if pred(hi) is false. pred is called O(log(hi - lo))
// times, never twice at one k.
template <typename P>
int first_true(int lo, int hi, const P& pred) {
  if (lo > hi || !pred(hi)) return hi + 1;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (pred(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

// The same, galloping up from lo (steps 1, 2, 4, ...) before bisecting: for
// an answer expected near lo, and a pred that costs more further up.
template <typename P>
int first_true_near(int lo, int hi, const P& pred) {
  int below = lo - 1;  // the largest k known to be false
  for (int step = 1;; step *= 2) {
    const int k = below + step > hi ? hi : below + step;
    if (pred(k)) return first_true(below + 1, k - 1, pred);  // k - 1 + 1 = k if none below is true
    if (k == hi) return hi + 1;
    below = k;
  }
}

}  // namespace synth::solvers
