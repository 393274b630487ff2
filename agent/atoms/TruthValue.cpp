#include "agent/atoms/TruthValue.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fetchworld::agent {

TruthValue::TruthValue(double strength, double confidence)
    : strength_(std::isnan(strength) ? 0.0 : std::clamp(strength, 0.0, 1.0)),
      confidence_(std::isnan(confidence) ? 0.0 : std::clamp(confidence, 0.0, kMaxConfidence)) {}

TruthValue TruthValue::fromCount(double strength, double count, double k) {
  return {strength, countToConfidence(count, k)};
}

double TruthValue::count(double k) const {
  return confidenceToCount(confidence_, k);
}

double countToConfidence(double count, double k) {
  if (!(count > 0)) return 0.0;
  return std::min(kMaxConfidence, count / (count + k));
}

double confidenceToCount(double confidence, double k) {
  const double c = std::clamp(confidence, 0.0, kMaxConfidence);
  return k * c / (1.0 - c);
}

std::string TruthValue::toString() const {
  char text[64];
  std::snprintf(text, sizeof text, "<%.2f, %.2g>", strength_, confidence_);
  return text;
}

}  // namespace fetchworld::agent
