// Tests the analogy between parallel implications: a renaming of concepts
// found from two cases, carried to knowledge of one of them.
#include <catch2/catch.hpp>

#include <string>

#include "WordedCases.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/Analogy.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld::agent;
using fetchworld::test::liftUnder;

namespace {

std::string text(const AtomSpace& space, const pln::Renaming& r) {
  std::string out;
  for (const auto& [from, to] : r) out += space.name(from) + "->" + space.name(to) + " ";
  return out;
}

bool isTold(const AtomSpace& space, Handle h) {
  return space.type(h) == AtomType::kEvaluationLink &&
         space.name(space.outgoing(h).front()) == "Told";
}

}  // namespace

TEST_CASE("two implications parallel under a renaming of concepts give that renaming") {
  AtomSpace space;
  const Handle block = readAtomese(space, liftUnder("block", "block-1")).front();
  const Handle ball = readAtomese(space, liftUnder("ball", "ball-1")).front();
  const auto r = pln::parallelRenaming(space, block, ball);
  REQUIRE(r);
  CHECK(text(space, *r) == "block->ball block-1->ball-1 ");
  // The context is a set: the order its states began in does not matter.
  const Handle ball_near_first =
      readAtomese(space, liftUnder("ball", "ball-1", "0.9 0.1", true)).front();
  const auto s = pln::parallelRenaming(space, block, ball_near_first);
  REQUIRE(s);
  CHECK(*s == *r);
  // An implication is parallel to itself under no renaming.
  const auto none = pln::parallelRenaming(space, block, block);
  REQUIRE(none);
  CHECK(none->empty());
}

TEST_CASE("a renaming is one to one and renames concepts only") {
  AtomSpace space;
  const Handle block = readAtomese(space, liftUnder("block", "block-1")).front();
  // Two concepts to one: the word and the object would both become "x".
  const Handle same = readAtomese(space, liftUnder("x", "x")).front();
  CHECK_FALSE(pln::parallelRenaming(space, block, same));
  // The other way round too.
  CHECK_FALSE(pln::parallelRenaming(space, same, block));
  // A different action (a GroundedSchemaNode) is no renaming of a concept.
  const Handle goto_block =
      readAtomese(space, "(PredictiveImplicationLink (stv 0.9 0.1) (SequentialAndLink " +
                             fetchworld::test::toldAtom("block") +
                             fetchworld::test::nearMe("block-1") +
                             fetchworld::test::tried("goto", "block-1") +
                             ") (EvaluationLink (PredicateNode \"Reward\")))")
          .front();
  CHECK_FALSE(pln::parallelRenaming(space, block, goto_block));
}

TEST_CASE("analogies come from pairs that differ in a marked element, both ways") {
  AtomSpace space;
  const Handle block = readAtomese(space, liftUnder("block", "block-1")).front();
  const Handle ball = readAtomese(space, liftUnder("ball", "ball-1")).front();
  // Parallel in the object only, under the same word: a plain variation, no analogy.
  const Handle can = readAtomese(space, liftUnder("block", "can-1")).front();
  pln::AnalogyFinder finder;
  const auto& analogies =
      finder.analogies(space, {block, ball, can}, [&](Handle h) { return isTold(space, h); });
  std::vector<std::string> found;
  for (const auto& a : analogies) found.push_back(text(space, a.renaming));
  std::sort(found.begin(), found.end());
  // block-1 -> can-1 under one word, and can-1 -> ball-1 with the word: the
  // can's implication is parallel to the ball's too.
  CHECK(found ==
        std::vector<std::string>{"ball->block ball-1->block-1 ", "ball->block ball-1->can-1 ",
                                 "block->ball block-1->ball-1 ", "block->ball can-1->ball-1 "});

  // The renaming carries knowledge of one case to the other.
  const Handle bring = readAtomese(space, fetchworld::test::bringUnder("block", "block-1")).front();
  const auto r = pln::parallelRenaming(space, block, ball);
  REQUIRE(r);
  const Handle told_block = space.outgoing(space.outgoing(bring).front()).front();
  const Handle told_ball = pln::findRenamed(space, told_block, *r);
  REQUIRE(told_ball);
  CHECK(pln::shorthand(space, told_ball) == "Told ball");
  // Never adds: the renamed antecedent is not in the space yet.
  CHECK_FALSE(pln::findRenamed(space, space.outgoing(bring).front(), *r));
}

TEST_CASE("a word no analogy pairs yet goes with the things no word is paired with") {
  AtomSpace space;
  const Handle ball = readAtomese(space, liftUnder("ball", "ball-1")).front();
  const Handle can = readAtomese(space, liftUnder("can", "can-1")).front();
  pln::AnalogyFinder finder;
  const auto& analogies =
      finder.analogies(space, {ball, can}, [&](Handle h) { return isTold(space, h); });
  REQUIRE(analogies.size() == 2);  // ball <-> can, with ball-1 <-> can-1
  const auto told = [&](const std::string& word) {
    return readAtomese(space, fetchworld::test::toldAtom(word)).front();
  };
  const auto node = [&](const std::string& name) {
    return space.addNode(AtomType::kConceptNode, name);
  };
  const std::vector<Handle> at_hand = {node("ball-1"), node("can-1"), node("block-1"),
                                       node("crate-1"), node("me")};
  const Handle source = space.outgoing(ball).front();
  std::vector<std::string> found;
  for (const auto& r :
       pln::exclusiveRenamings(space, told("ball"), told("block"), analogies, at_hand, source)) {
    found.push_back(text(space, r));
  }
  std::sort(found.begin(), found.end());
  // ball-1 goes with "ball", can-1 with "can", and "me" is in what is carried.
  CHECK(found ==
        std::vector<std::string>{"ball->block ball-1->block-1 ", "ball->block ball-1->crate-1 "});
  // A word paired already is left to its analogy.
  CHECK(pln::exclusiveRenamings(space, told("ball"), told("can"), analogies, at_hand, source)
            .empty());
  // Nor is anything known of a word in no analogy ("sit"): which of its concepts would go?
  const Handle sit = readAtomese(space, liftUnder("sit", "ball-1")).front();
  CHECK(pln::exclusiveRenamings(space, told("sit"), told("block"), analogies, at_hand,
                                space.outgoing(sit).front())
            .empty());
}
