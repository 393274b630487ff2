#include "agent/pln/TemporalFormulas.h"

#include <algorithm>

namespace fetchworld::agent::pln {

double timeWeight(const Interval& x, const Interval& y, double k) {
  if (y.end < x.start) return 0.0;
  const double diff = y.start - x.end;
  if (diff <= 0) return 1.0;
  return k / (diff + k);
}

TruthValue predictiveImplication(const std::vector<Interval>& a, const std::vector<Interval>& b,
                                 double k, double K) {
  if (a.empty()) return TruthValue::unknown();
  double sum = 0;
  for (const Interval& x : a) {
    double best = 0;
    for (const Interval& y : b) best = std::max(best, timeWeight(x, y, k));
    sum += best;
  }
  return TruthValue::fromCount(sum / static_cast<double>(a.size()), static_cast<double>(a.size()),
                               K);
}

}  // namespace fetchworld::agent::pln
