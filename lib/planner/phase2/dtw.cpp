#include "planner/phase2/dtw.hpp"

#include <algorithm>
#include <limits>

namespace segman {

double dtw_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return kInf;

  // Rows run over the longer sequence, the two kept rows over the shorter one.
  const std::vector<Vec2>& rows = a.size() >= b.size() ? a : b;
  const std::vector<Vec2>& cols = a.size() >= b.size() ? b : a;
  const std::size_t m = cols.size();

  // previous[j + 1] = D(i - 1, j); index 0 is the D(., -1) = +inf border.
  std::vector<double> previous(m + 1, kInf), current(m + 1, kInf);
  previous[0] = 0.0;  // D(-1, -1) = 0 so that D(0, 0) = |a_0 - b_0|
  for (const Vec2& p : rows) {
    current[0] = kInf;
    for (std::size_t j = 0; j < m; ++j) {
      const double best = std::min({previous[j + 1], current[j], previous[j]});
      current[j + 1] = (p - cols[j]).norm() + best;
    }
    std::swap(previous, current);
    previous[0] = kInf;  // after the first row, D(i, -1) = +inf
  }
  return previous[m];
}

}  // namespace segman
