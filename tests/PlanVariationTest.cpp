// Tests PlanVariation: what an agent tries when knowledge it followed no longer holds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "agent/atoms/Atomese.h"
#include "agent/control/PlanVariation.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "agent/pln/Unifier.h"

using namespace fetchworld::agent;

namespace {

const char* kFetch = R"((PredictiveImplicationLink (stv 0.1 0.5)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "holding") (ConceptNode "ball-1"))
    (EvaluationLink (PredicateNode "near") (ListLink (ConceptNode "me") (ConceptNode "person-1")))
    (EvaluationLink (PredicateNode "try")
      (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "ball-1"))))
  (EvaluationLink (PredicateNode "Reward")))
)";

std::vector<std::string> antecedents(AtomSpace& space,
                                     const std::vector<PlanVariation::Variant>& v) {
  std::vector<std::string> out;
  for (const auto& x : v) out.push_back(pln::shorthand(space, x.antecedent));
  return out;
}

}  // namespace

TEST_CASE("a variation puts another object at hand in the place of one the implication names") {
  AtomSpace space;
  const Handle implication = readAtomese(space, kFetch).front();
  const Handle ball = space.findNode(AtomType::kConceptNode, "ball-1");
  const Handle person = space.findNode(AtomType::kConceptNode, "person-1");
  const Handle crate = space.addNode(AtomType::kConceptNode, "crate-1");
  std::mt19937_64 rng(1);
  PlanVariation variation;
  auto v = variation.variants(space, implication, {ball, person, crate}, 2, rng);
  auto text = antecedents(space, v);
  std::sort(text.begin(), text.end());
  // "me" is no object at hand: it stays.
  CHECK(text ==
        std::vector<std::string>{"SeqAnd(holding ball-1, near(me, crate-1), try drop ball-1)",
                                 "SeqAnd(holding crate-1, near(me, person-1), try drop crate-1)"});

  // The least tried come first, and one tried twice is no longer offered.
  const auto crate_for_person = std::find_if(
      v.begin(), v.end(), [&](const auto& x) { return x.renaming.front().first == person; });
  REQUIRE(crate_for_person != v.end());
  const PlanVariation::Variant tried = *crate_for_person;
  variation.tried(implication, tried, 1.0);
  v = variation.variants(space, implication, {ball, person, crate}, 2, rng);
  REQUIRE(v.size() == 2);
  CHECK(v.front().renaming.front().first == ball);
  variation.tried(implication, tried, 0.5);  // a try cut short counts half
  CHECK(variation.variants(space, implication, {ball, person, crate}, 2, rng).size() == 2);
  variation.tried(implication, tried, 0.5);
  v = variation.variants(space, implication, {ball, person, crate}, 2, rng);
  REQUIRE(v.size() == 1);
  CHECK(v.front().renaming.front().first == ball);

  // Of an implication that names nothing at hand there is no variation.
  CHECK(variation.variants(space, implication, {crate}, 2, rng).empty());
}

TEST_CASE(
    "a variation that brought the goal is followed again in the same given facts until it "
    "fails there once") {
  AtomSpace space;
  const Handle implication = readAtomese(space, kFetch).front();
  const Handle person = space.findNode(AtomType::kConceptNode, "person-1");
  const Handle crate = space.addNode(AtomType::kConceptNode, "crate-1");
  const Handle told_fetch = readAtomese(space, R"((EvaluationLink (PredicateNode "Told")
    (ConceptNode "fetch")))")
                                .front();
  const Handle told_sit = readAtomese(space, R"((EvaluationLink (PredicateNode "Told")
    (ConceptNode "sit")))")
                              .front();
  PlanVariation variation;
  const auto crate_for_person = PlanVariation::of(space, implication, {{person, crate}});
  CHECK_FALSE(variation.confirmed(space, implication, {told_fetch}));

  variation.outcome(implication, crate_for_person, {told_fetch}, true);
  const auto confirmed = variation.confirmed(space, implication, {told_fetch});
  REQUIRE(confirmed);
  CHECK(pln::shorthand(space, confirmed->antecedent) ==
        "SeqAnd(holding ball-1, near(me, crate-1), try drop ball-1)");
  // Tried any number of times, it stays confirmed: only its outcome counts.
  for (int i = 0; i < 5; ++i) variation.tried(implication, crate_for_person, 1.0);
  CHECK(variation.confirmed(space, implication, {told_fetch}));
  // Brought about under one word, it says nothing of another.
  CHECK_FALSE(variation.confirmed(space, implication, {told_sit}));
  CHECK_FALSE(variation.confirmed(space, implication, {}));
  // A failure under another word does not undo it here; one here does.
  variation.outcome(implication, crate_for_person, {told_sit}, false);
  CHECK(variation.confirmed(space, implication, {told_fetch}));
  variation.outcome(implication, crate_for_person, {told_fetch}, false);
  CHECK_FALSE(variation.confirmed(space, implication, {told_fetch}));
}
