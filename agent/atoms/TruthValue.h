#pragma once
// A simple PLN truth value: strength s in [0, 1] and confidence c in [0, 1),
// with the evidence count n = K c / (1 - c) derived from them (K = 800 by
// default, as in OpenCog). Stored as (s, c) so that Atomese text written with
// shortest round-trip numbers reloads bit for bit.

#include <string>

namespace fetchworld::agent {

inline constexpr double kDefaultK = 800.0;
// Confidence never reaches 1: even "certain" knowledge can be revised.
inline constexpr double kMaxConfidence = 0.9999;

class TruthValue {
 public:
  constexpr TruthValue() = default;
  // Clamps strength to [0, 1] and confidence to [0, kMaxConfidence].
  TruthValue(double strength, double confidence);

  static TruthValue fromCount(double strength, double count, double k = kDefaultK);
  // The default of a new atom: nothing known.
  static constexpr TruthValue unknown() { return {}; }

  double strength() const { return strength_; }
  double confidence() const { return confidence_; }
  double count(double k = kDefaultK) const;
  bool isUnknown() const { return confidence_ == 0.0; }

  bool operator==(const TruthValue&) const = default;

  // "<0.80, 0.0099>" in the paper's notation.
  std::string toString() const;

 private:
  double strength_ = 0.0;
  double confidence_ = 0.0;
};

double countToConfidence(double count, double k = kDefaultK);
double confidenceToCount(double confidence, double k = kDefaultK);

}  // namespace fetchworld::agent
