// Tests agent/atoms/TruthValue and agent/pln/Formulas, TemporalFormulas with
// hand-computed vectors and the edge cases.
#include <catch2/catch.hpp>

#include "agent/pln/Formulas.h"
#include "agent/pln/TemporalFormulas.h"

using namespace fetchworld::agent;
using namespace fetchworld::agent::pln;

TEST_CASE("confidence and count convert with K = 800 and confidence stays below 1") {
  CHECK(countToConfidence(800) == Approx(0.5));
  CHECK(confidenceToCount(0.5) == Approx(800));
  CHECK(TruthValue::fromCount(0.8, 8).confidence() == Approx(8.0 / 808));
  CHECK(TruthValue(1, 1).confidence() == kMaxConfidence);
  CHECK(countToConfidence(1e15) <= kMaxConfidence);
  CHECK(TruthValue(1.5, -2) == TruthValue(1, 0));
  CHECK(TruthValue::fromCount(0.5, 0).isUnknown());
  CHECK(TruthValue(0.8, 0.0099).toString() == "<0.80, 0.0099>");
}

TEST_CASE("modus ponens: sB = sAB sA + d (1 - sA), cB = min(cAB, cA)") {
  const TruthValue b = modusPonens({0.8, 0.1}, {0.5, 0.3}, 0.2);
  CHECK(b.strength() == Approx(0.8 * 0.5 + 0.2 * 0.5));
  CHECK(b.confidence() == Approx(0.1));
  CHECK(modusPonens({0.8, 0.0099}, {1, 0.01}, 0.2).strength() == Approx(0.8));
  CHECK(modusPonens({0.8, 0.5}, {0, 0.5}, 0.2).strength() == Approx(0.2));
}

TEST_CASE("deduction from hand-computed vectors") {
  // sAC = 0.6 * 0.7 + 0.4 * (0.6 - 0.4 * 0.7) / 0.6 = 0.42 + 0.21333...
  const auto ac = deduction({0.6, 0.2}, {0.7, 0.1}, 0.5, 0.4, 0.6, 0.9);
  REQUIRE(ac);
  CHECK(ac->strength() == Approx(0.6333333333));
  CHECK(ac->confidence() == Approx(0.09));
}

TEST_CASE("deduction with sB near 1 gives sC") {
  const auto ac = deduction({0.999, 0.2}, {0.7, 0.2}, 0.5, 0.995, 0.7, 0.9);
  REQUIRE(ac);
  CHECK(ac->strength() == Approx(0.7));
}

TEST_CASE("inconsistent deduction premises give no conclusion") {
  // P(B|A) = 0.9 is impossible when P(A) = 0.5 and P(B) = 0.2 (at most 0.4).
  CHECK_FALSE(deduction({0.9, 0.2}, {0.5, 0.2}, 0.5, 0.2, 0.5, 0.9));
  // Likewise for B -> C: P(C|B) >= (sB + sC - 1) / sB = 0.75 when sB = 0.8, sC = 0.95.
  CHECK_FALSE(deduction({0.9, 0.2}, {0.5, 0.2}, 0.5, 0.8, 0.95, 0.9));
  CHECK_FALSE(deduction({0.5, 0.2}, {0.5, 0.2}, 0.0, 0.5, 0.5, 0.9));  // P(A) = 0
  CHECK(consistentConditional(0.5, 0.4, 0.8));
  CHECK_FALSE(consistentConditional(0.5, 0.4, 0.81));
}

TEST_CASE("inversion is Bayes' rule and refuses what the term probabilities rule out") {
  // P(A|B) = P(B|A) P(A) / P(B) = 0.6 * 0.2 / 0.4.
  const auto ba = inversion({0.6, 0.5}, 0.2, 0.4, 0.9);
  REQUIRE(ba);
  CHECK(ba->strength() == Approx(0.3));
  CHECK(ba->confidence() == Approx(0.45));
  CHECK_FALSE(inversion({0.6, 0.5}, 0.8, 0.1, 0.9));  // P(B|A) <= P(B) / P(A) = 0.125
  CHECK_FALSE(inversion({0.6, 0.5}, 0.0, 0.4, 0.9));
}

TEST_CASE("similarity from two inheritances, Or and Not") {
  const TruthValue sim = similarityFromInheritance({0.9, 0.8}, {0.6, 0.7});
  CHECK(sim.strength() == Approx(1.0 / (1.0 / 0.9 + 1.0 / 0.6 - 1.0)));
  CHECK(sim.confidence() == Approx(0.7));
  CHECK(similarityFromInheritance({1, 0.5}, {1, 0.5}).strength() == Approx(1.0));
  CHECK(similarityFromInheritance({0, 0.5}, {0.7, 0.5}).strength() == 0.0);
  const TruthValue parts[] = {{0.5, 0.9}, {0.4, 0.8}};
  const TruthValue either = disjunction(parts);
  CHECK(either.strength() == Approx(0.7));
  CHECK(either.confidence() == Approx(0.8));
  CHECK(disjunction({}).isUnknown());
  CHECK(negation({0.3, 0.6}).strength() == Approx(0.7));
  CHECK(negation({0.3, 0.6}).confidence() == Approx(0.6));
}

TEST_CASE("SimpleAND multiplies strengths and takes the least confidence") {
  const TruthValue tvs[] = {{0.5, 0.2}, {0.8, 0.1}, {1.0, 0.9}};
  const TruthValue and3 = simpleAnd(tvs);
  CHECK(and3.strength() == Approx(0.4));
  CHECK(and3.confidence() == Approx(0.1));
  CHECK(simpleAnd({}).isUnknown());
}

TEST_CASE("revision of disjoint evidence adds the counts") {
  const TruthValue a = TruthValue::fromCount(1.0, 10);
  const TruthValue b = TruthValue::fromCount(0.5, 30);
  const TruthValue r = revision(a, b);
  CHECK(r.strength() == Approx((10 * 1.0 + 30 * 0.5) / 40));
  CHECK(r.count() == Approx(40));
  CHECK(revision(a, b, 0.2).count() == Approx(40 - 0.2 * 10));
  CHECK(revision(TruthValue::unknown(), TruthValue::unknown()).isUnknown());
  CHECK(revision(a, TruthValue::unknown()).strength() == Approx(1.0));
}

TEST_CASE("the remainder of an implication is the evidence a more specific one does not cover") {
  const TruthValue general = TruthValue::fromCount(0.64, 24);
  const TruthValue specific = TruthValue::fromCount(0.91, 16);
  const TruthValue r = remainder(general, specific);
  CHECK(r.strength() == Approx((0.64 * 24 - 0.91 * 16) / 8));
  CHECK(r.count() == Approx(8));
  CHECK(remainder(general, TruthValue::fromCount(0.64, 24)).isUnknown());  // all covered
  CHECK(remainder(TruthValue::fromCount(0.2, 10), TruthValue::fromCount(1.0, 5)).strength() ==
        0.0);  // clamped: inconsistent counts claim no negative evidence
}

TEST_CASE("the time weight w = k / (diff + k)") {
  const double k = 2.0;
  CHECK(timeWeight({0, 1}, {1, 2}, k) == 1.0);          // y starts as x ends
  CHECK(timeWeight({0, 1}, {3, 4}, k) == Approx(0.5));  // diff 2
  CHECK(timeWeight({0, 1}, {0.5, 3}, k) == 1.0);        // overlapping
  CHECK(timeWeight({5, 6}, {1, 2}, k) == 0.0);          // y over before x began
  CHECK(timeWeight({0, 1}, {9, 9}, k) > timeWeight({0, 1}, {11, 11}, k));
  // Three antecedent events: followed at once, after 2 s, never.
  const TruthValue tv = predictiveImplication({{0, 1}, {10, 11}, {20, 21}}, {{1, 1}, {13, 13}}, k);
  CHECK(tv.strength() == Approx((1.0 + 0.5 + 0.0) / 3));
  CHECK(tv.count() == Approx(3));
}
