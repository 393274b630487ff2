#include "agent/control/TryCounts.h"

#include <algorithm>
#include <cmath>

namespace fetchworld::agent {

void TryCounts::tried(std::vector<Handle> context, Handle execution) {
  std::sort(context.begin(), context.end());
  counts_[{std::move(context), execution}] += 1.0;
}

double TryCounts::count(std::vector<Handle> context, Handle execution) const {
  std::sort(context.begin(), context.end());
  const auto it = counts_.find({std::move(context), execution});
  return it == counts_.end() ? 0.0 : it->second;
}

double TryCounts::novelty(std::vector<Handle> context, Handle execution, double exponent) const {
  return std::pow(1.0 + count(std::move(context), execution), -exponent);
}

}  // namespace fetchworld::agent
