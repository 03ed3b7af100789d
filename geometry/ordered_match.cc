#include "geometry/ordered_match.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace synth::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double dist2(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// One direction over a precomputed cost table: dist[i * m + k] is the squared
// distance of target i to curve sample k (infinite where the sample is
// invalid). Unrolled position u of start s is sample (s + dir * u) mod m.
void match_direction(const std::vector<double>& dist, int m, int n, const std::vector<int>& starts, int dir,
                     OrderedMatch* best) {
  // Column order of the unrolled curve, twice round so no modulo is needed.
  std::vector<int> col(static_cast<size_t>(2 * m));
  for (int j = 0; j < 2 * m; ++j) col[static_cast<size_t>(j)] = ((dir * j) % m + m) % m;
  std::vector<double> cost(static_cast<size_t>(m)), next(static_cast<size_t>(m));
  std::vector<int> from(static_cast<size_t>(n * m));
  const int span = m - n;  // slack: target i sits at u in [i, i + span]
  for (int s : starts) {
    // With dir = -1, start s is column position (m - s) mod m of the unrolled order.
    const int base = dir > 0 ? s : (m - s) % m;
    if (!std::isfinite(dist[static_cast<size_t>(s)])) continue;
    std::fill(cost.begin(), cost.end(), kInf);
    cost[0] = dist[static_cast<size_t>(s)];
    for (int i = 1; i < n; ++i) {
      double run = kInf;
      int arg = -1;
      const double* row = &dist[static_cast<size_t>(i * m)];
      int* back = &from[static_cast<size_t>(i * m)];
      for (int u = i; u <= i + span; ++u) {
        const double prev = cost[static_cast<size_t>(u - 1)];
        if (prev < run) {
          run = prev;
          arg = u - 1;
        }
        next[static_cast<size_t>(u)] = run + row[col[static_cast<size_t>(base + u)]];
        back[u] = arg;
      }
      std::swap(cost, next);
    }
    int u_end = -1;
    double total = kInf;
    for (int u = n - 1; u < m; ++u) {
      if (cost[static_cast<size_t>(u)] < total) {
        total = cost[static_cast<size_t>(u)];
        u_end = u;
      }
    }
    if (u_end < 0 || !(total < best->cost)) continue;
    best->ok = true;
    best->cost = total;
    best->direction = dir;
    best->sample.assign(static_cast<size_t>(n), 0);
    int u = u_end;
    for (int i = n - 1; i >= 0; --i) {
      best->sample[static_cast<size_t>(i)] = col[static_cast<size_t>(base + u)];
      if (i > 0) u = from[static_cast<size_t>(i * m + u)];
    }
  }
}

}  // namespace

OrderedMatch match_in_order(const std::vector<Point2>& curve, const std::vector<bool>& valid,
                            const std::vector<Point2>& targets, int start_candidates) {
  OrderedMatch best;
  best.cost = kInf;
  const int m = static_cast<int>(curve.size());
  const int n = static_cast<int>(targets.size());
  if (n == 0 || m < n || valid.size() != curve.size()) return best;
  std::vector<int> starts(static_cast<size_t>(m));
  std::iota(starts.begin(), starts.end(), 0);
  if (start_candidates > 0 && start_candidates < m) {
    auto d0 = [&](int k) {
      return valid[static_cast<size_t>(k)] ? dist2(targets[0], curve[static_cast<size_t>(k)]) : kInf;
    };
    std::partial_sort(starts.begin(), starts.begin() + start_candidates, starts.end(),
                      [&](int a, int b) { return d0(a) < d0(b) || (d0(a) == d0(b) && a < b); });
    starts.resize(static_cast<size_t>(start_candidates));
  }
  std::vector<double> dist(static_cast<size_t>(n * m));
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < m; ++k) {
      dist[static_cast<size_t>(i * m + k)] =
          valid[static_cast<size_t>(k)] ? dist2(targets[static_cast<size_t>(i)], curve[static_cast<size_t>(k)]) : kInf;
    }
  }
  match_direction(dist, m, n, starts, +1, &best);
  match_direction(dist, m, n, starts, -1, &best);
  if (!best.ok) best.cost = 0.0;
  return best;
}

std::vector<int> match_nearest(const std::vector<Point2>& curve, const std::vector<bool>& valid,
                               const std::vector<Point2>& targets) {
  std::vector<int> out;
  out.reserve(targets.size());
  for (const Point2& t : targets) {
    int arg = -1;
    double best = kInf;
    for (size_t k = 0; k < curve.size(); ++k) {
      if (!valid[k]) continue;
      const double d = dist2(t, curve[k]);
      if (d < best) {
        best = d;
        arg = static_cast<int>(k);
      }
    }
    out.push_back(arg);
  }
  return out;
}

}  // namespace synth::geometry
