#include "agent/pln/Formulas.h"

#include <algorithm>
#include <cmath>

namespace fetchworld::agent::pln {
namespace {
constexpr double kTolerance = 1e-9;
}

TruthValue modusPonens(const TruthValue& implication, const TruthValue& antecedent,
                       double default_strength) {
  const double sA = antecedent.strength();
  const double s = implication.strength() * sA + default_strength * (1.0 - sA);
  return {s, std::min(implication.confidence(), antecedent.confidence())};
}

double evidenceWeighted(const TruthValue& tv, double prior) {
  const double n = tv.count();
  return tv.strength() * n / (n + prior);
}

bool consistentConditional(double sA, double sB, double sAB) {
  if (!(sA > 0)) return false;
  const double low = std::max((sA + sB - 1.0) / sA, 0.0);
  const double high = std::min(sB / sA, 1.0);
  return sAB >= low - kTolerance && sAB <= high + kTolerance;
}

std::optional<TruthValue> deduction(const TruthValue& ab, const TruthValue& bc, double sA,
                                    double sB, double sC, double confidence_factor) {
  const double sAB = ab.strength(), sBC = bc.strength();
  if (!consistentConditional(sA, sB, sAB) || !consistentConditional(sB, sC, sBC)) {
    return std::nullopt;
  }
  double sAC;
  if (sB > 0.99) {
    sAC = sC;
  } else {
    sAC = sAB * sBC + (1.0 - sAB) * (sC - sB * sBC) / (1.0 - sB);
  }
  return TruthValue(std::clamp(sAC, 0.0, 1.0),
                    confidence_factor * std::min(ab.confidence(), bc.confidence()));
}

std::optional<TruthValue> inversion(const TruthValue& ab, double sA, double sB,
                                    double confidence_factor) {
  if (!consistentConditional(sA, sB, ab.strength()) || !(sB > 0)) return std::nullopt;
  return TruthValue(std::clamp(ab.strength() * sA / sB, 0.0, 1.0),
                    confidence_factor * ab.confidence());
}

TruthValue similarityFromInheritance(const TruthValue& ab, const TruthValue& ba) {
  const double c = std::min(ab.confidence(), ba.confidence());
  if (!(ab.strength() > 0) || !(ba.strength() > 0)) return {0.0, c};
  return {1.0 / (1.0 / ab.strength() + 1.0 / ba.strength() - 1.0), c};
}

TruthValue disjunction(std::span<const TruthValue> disjuncts) {
  if (disjuncts.empty()) return TruthValue::unknown();
  double none = 1.0, c = 1.0;
  for (const TruthValue& t : disjuncts) {
    none *= 1.0 - t.strength();
    c = std::min(c, t.confidence());
  }
  return {1.0 - none, c};
}

TruthValue negation(const TruthValue& tv) {
  return {1.0 - tv.strength(), tv.confidence()};
}

TruthValue simpleAnd(std::span<const TruthValue> conjuncts) {
  if (conjuncts.empty()) return TruthValue::unknown();
  double s = 1.0, c = 1.0;
  for (const TruthValue& t : conjuncts) {
    s *= t.strength();
    c = std::min(c, t.confidence());
  }
  return {s, c};
}

TruthValue revision(const TruthValue& a, const TruthValue& b, double overlap) {
  const double n1 = a.count(), n2 = b.count();
  if (n1 + n2 <= 0) return TruthValue::unknown();
  const double s = (n1 * a.strength() + n2 * b.strength()) / (n1 + n2);
  const double n = n1 + n2 - overlap * std::min(n1, n2);
  return TruthValue::fromCount(s, n);
}

TruthValue withFailures(const TruthValue& tv, double failures) {
  return revision(tv, TruthValue::fromCount(0.0, failures));
}

TruthValue remainder(const TruthValue& general, const TruthValue& specific) {
  const double n = general.count() - specific.count();
  if (n < 1.0) return TruthValue::unknown();
  const double positive =
      general.strength() * general.count() - specific.strength() * specific.count();
  return TruthValue::fromCount(std::clamp(positive / n, 0.0, 1.0), n);
}

TruthValue generalisation(std::span<const TruthValue> instances, double prior) {
  double n = 0, positive = 0, m = 0;
  for (const TruthValue& t : instances) {
    if (t.isUnknown()) continue;
    n += t.count();
    positive += t.count() * t.strength();
    ++m;
  }
  if (n <= 0) return TruthValue::unknown();
  return TruthValue::fromCount(positive / n, n * m / (m + prior));
}

double intensionalInheritance(std::span<const std::string> a, std::span<const std::string> b) {
  if (b.empty()) return 0.0;
  std::size_t shared = 0;
  for (const auto& p : b) shared += std::find(a.begin(), a.end(), p) != a.end();
  return static_cast<double>(shared) / static_cast<double>(b.size());
}

TruthValue kindInstantiation(const TruthValue& kind_level, double w) {
  if (w <= 0 || kind_level.isUnknown()) return TruthValue::unknown();
  w = std::min(w, 1.0);
  return TruthValue::fromCount(kind_level.strength() * w, kind_level.count() * w);
}

}  // namespace fetchworld::agent::pln
