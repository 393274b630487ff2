// Tests agent/pln/BackwardChainer, Schematizer and TrajectoryPrinter on the
// paper's fetch knowledge base (tests/data/fetch-kb.scm).
#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "KnowledgeBases.h"
#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld;
using namespace fetchworld::agent;
using namespace fetchworld::agent::pln;

namespace {
Handle rewardGoal(AtomSpace& s) {
  return s.addLink(AtomType::kEvaluationLink, {s.addNode(AtomType::kPredicateNode, "Reward")});
}

std::string plan(const AtomSpace& s, const ProofTree& proof) {
  return schematize(s, proof).toString();
}

const char* kFetchPlan = "try goto Ball\ntry lift Ball\ntry goto Teacher\ntry drop Ball\n";
}  // namespace

TEST_CASE("the chainer finds the fetch plan in the paper's knowledge base") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == kFetchPlan);
  // The formulas: holding Ball = MP(<1, 0.01>, SeqAnd(done goto, done lift) = <1, 0.9999>)
  // = <1, 0.01>; SeqAnd(holding, done goto T, done drop) = <1, 0.01>;
  // Reward = MP(<0.8, 0.0099>, <1, 0.01>) = <0.8 * 1 + 0.2 * 0, min(0.0099, 0.01)>.
  CHECK(proof.rootNode().tv.strength() == Approx(0.80));
  CHECK(proof.rootNode().tv.confidence() == Approx(0.0099));
  CHECK(proof.rootNode().rule == pln::Rule::kModusPonens);
  CHECK(chainer.stats().steps > 5);
  CHECK_FALSE(chainer.stats().budget_exhausted);

  const std::string text = trajectoryText(s, proof);
  INFO(text);
  CHECK(text.rfind("Reward <0.80, 0.0099> [1] by ModusPonensRule from", 0) == 0);
  CHECK_THAT(text, Catch::Contains("SeqAnd(holding Ball, done goto Teacher, done drop Ball) "
                                   "<1.00, 0.01> [2] by SimpleANDRule from"));
  CHECK_THAT(text, Catch::Contains("done goto Ball <1.00, 1> ") &&
                       Catch::Contains("by RewritingRule from"));
  CHECK_THAT(text, Catch::Contains("try goto Ball <1.00, 1> [") &&
                       Catch::Contains("by CrispUnificationRule from"));
  std::ostringstream dot;
  writeTrajectoryDot(s, proof, dot);
  CHECK(dot.str().rfind("digraph inference {", 0) == 0);
  CHECK_THAT(dot.str(), Catch::Contains("ModusPonensRule") && Catch::Contains(" -> "));
}

TEST_CASE("the chainer fills PredictiveImplication($X, Reward) with the action sequence") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  const Handle target = s.addLink(AtomType::kPredictiveImplicationLink,
                                  {s.addNode(AtomType::kVariableNode, "$1"), rewardGoal(s)});
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(target);
  REQUIRE(proof.found);
  CHECK(proof.rootNode().rule == pln::Rule::kActionSequenceFill);
  CHECK(shorthand(s, proof.rootNode().atom) ==
        "PredImp(SeqAnd(try goto Ball, try lift Ball, try goto Teacher, try drop Ball), Reward)");
  CHECK(proof.rootNode().tv.strength() == Approx(0.8));
  CHECK(plan(s, proof) == kFetchPlan);
}

TEST_CASE("padded with distractors the chainer still picks the fetch plan") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  test::addIrrelevantAtoms(s, 10000, 1);
  test::addDistractors(s, 1000, 2);
  // Hand-made ones at the margins: stronger but barely observed, and as
  // strong as the fetch implication but for another object.
  const Handle reward = rewardGoal(s);
  const Handle crate_drop =
      s.addLink(AtomType::kSequentialAndLink,
                {test::evaluation(s, "holding", "Ball"), test::doneAction(s, "goto", "Crate"),
                 test::doneAction(s, "drop", "Ball")});
  s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {crate_drop, reward}),
                  {0.95, 0.002});
  s.setTruthValue(
      s.addLink(AtomType::kPredictiveImplicationLink, {test::doneAction(s, "bark", ""), reward}),
      {0.3, 0.0099});
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(reward);
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == kFetchPlan);
  CHECK(proof.rootNode().tv.strength() == Approx(0.80));
  CHECK_FALSE(chainer.stats().budget_exhausted);
}

TEST_CASE("a chain of 300 actions is planned whole, and the distractors are never explored") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_AGENT_DATA_DIR "/action-axioms.scm");
  const Handle reward = test::addActionChain(s, 300);
  ChainerOptions o;
  o.max_steps = 100000;
  BackwardChainer chainer(s, o);
  const ProofTree proof = chainer.prove(reward);
  REQUIRE(proof.found);
  const auto steps = schematize(s, proof).steps;
  REQUIRE(steps.size() == 300);
  CHECK(steps.front().arguments == std::vector<std::string>{"x1"});
  CHECK(steps.back().arguments == std::vector<std::string>{"x300"});
  // Each link of the chain once: its state, its SequentialAnd, its try and the try's axiom.
  CHECK(chainer.stats().steps <= 4 * 300);

  // With the fetch knowledge found first, branch and bound leaves the weaker
  // distractors unexplored: the search takes no more steps than without them.
  AtomSpace plain, padded;
  loadAtomeseFile(plain, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  loadAtomeseFile(padded, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  test::addDistractors(padded, 1000, 2);
  BackwardChainer alone(plain), among(padded);
  REQUIRE(alone.prove(rewardGoal(plain)).found);
  const ProofTree with = among.prove(rewardGoal(padded));
  REQUIRE(with.found);
  CHECK(plan(padded, with) == kFetchPlan);
  CHECK(among.stats().steps == alone.stats().steps);
}

TEST_CASE("OpenCog's forms: a one-argument ListLink is the argument, and AndLink is unordered") {
  // Every evaluation's argument in a ListLink, as OpenCog users write them: the same plan.
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb-listlinks.scm");
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == kFetchPlan);
  CHECK(proof.rootNode().tv.strength() == Approx(0.80));
  const auto tries = readAtomese(
      s, R"((EvaluationLink (PredicateNode "try") (ListLink (ConceptNode "x"))))", "test");
  CHECK(
      tries.at(0) ==
      readAtomese(s, R"((EvaluationLink (PredicateNode "try") (ConceptNode "x")))", "test").at(0));
  // Two arguments keep their ListLink.
  const auto two = readAtomese(
      s,
      R"((EvaluationLink (PredicateNode "near") (ListLink (ConceptNode "a") (ConceptNode "b"))))",
      "test");
  CHECK(s.type(s.outgoing(two.at(0), 1)) == AtomType::kListLink);

  // A stored (AndLink A B) is (AndLink B A): its truth value proves either.
  AtomSpace t;
  readAtomese(t, R"((AndLink (stv 0.7 0.5) (ConceptNode "A") (ConceptNode "B")))", "test");
  const Handle ba =
      readAtomese(t, R"((AndLink (ConceptNode "B") (ConceptNode "A")))", "test").at(0);
  CHECK(t.truthValue(ba).strength() == Approx(0.7));
  const Handle goal =
      t.addLink(AtomType::kImplicationLink,
                {t.addNode(AtomType::kConceptNode, "C"),
                 t.addLink(AtomType::kAndLink, {t.addNode(AtomType::kConceptNode, "B"),
                                                t.addNode(AtomType::kConceptNode, "A")})});
  CHECK(goal ==
        t.findLink(AtomType::kImplicationLink, {t.addNode(AtomType::kConceptNode, "C"), ba}));
  // A SequentialAnd keeps its order.
  const Handle ab =
      t.addLink(AtomType::kSequentialAndLink,
                {t.findNode(AtomType::kConceptNode, "A"), t.findNode(AtomType::kConceptNode, "B")});
  CHECK(ab != t.addLink(AtomType::kSequentialAndLink, {t.findNode(AtomType::kConceptNode, "B"),
                                                       t.findNode(AtomType::kConceptNode, "A")}));
}

TEST_CASE("with the stage-1 knowledge alone the plan is goto Ball, lift Ball") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-stage1-kb.scm");
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto Ball\ntry lift Ball\n");
  CHECK(proof.rootNode().tv.strength() == Approx(0.83));
  CHECK(proof.rootNode().tv.confidence() == Approx(0.006));
}

TEST_CASE("cycles end, sub-goals are proved once, and the budget is respected") {
  AtomSpace s;
  const Handle reward = rewardGoal(s);
  const Handle holding = test::evaluation(s, "holding", "Ball");
  // Reward <-> holding, and nothing grounded: no proof, and no endless loop.
  s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {holding, reward}), {0.9, 0.1});
  s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {reward, holding}), {0.9, 0.1});
  BackwardChainer chainer(s);
  CHECK_FALSE(chainer.prove(reward).found);
  CHECK(chainer.stats().steps <= 3);

  // A goal needed twice is expanded once.
  AtomSpace t;
  loadAtomeseFile(t, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  BackwardChainer counted(t);
  counted.prove(rewardGoal(t));
  CHECK(counted.stats().goals == counted.stats().steps);

  ChainerOptions tight;
  tight.max_steps = 3;
  BackwardChainer limited(t, tight);
  CHECK_FALSE(limited.prove(rewardGoal(t)).found);
  CHECK(limited.stats().budget_exhausted);
}

TEST_CASE("deduction chains implications when the node probabilities are known") {
  AtomSpace s;
  const Handle a = test::evaluation(s, "near", "Teacher");
  const Handle b = test::evaluation(s, "holding", "Ball");
  const Handle c = rewardGoal(s);
  s.setTruthValue(a, {0.5, 0.5});
  s.setTruthValue(b, {0.4, 0.5});
  s.setTruthValue(c, {0.6, 0.5});
  s.setTruthValue(s.addLink(AtomType::kImplicationLink, {a, b}), {0.6, 0.2});
  s.setTruthValue(s.addLink(AtomType::kImplicationLink, {b, c}), {0.7, 0.1});
  const Handle goal = s.addLink(AtomType::kImplicationLink, {a, c});
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(goal);
  REQUIRE(proof.found);
  CHECK(std::string(proof.rootNode().rule.name) == "DeductionRule");
  CHECK(proof.rootNode().tv.strength() == Approx(0.6333333333));
}

TEST_CASE("deduction chains inheritance too, with the same formula") {
  AtomSpace s;
  // As an OpenCog user writes it: ball-1 is a ball, a ball is a toy, with node probabilities.
  readAtomese(s, R"(
    (ConceptNode "ball-1" (stv 0.5 0.5))
    (ConceptNode "ball" (stv 0.4 0.5))
    (ConceptNode "toy" (stv 0.6 0.5))
    (InheritanceLink (stv 0.6 0.2) (ConceptNode "ball-1") (ConceptNode "ball"))
    (InheritanceLink (stv 0.7 0.1) (ConceptNode "ball") (ConceptNode "toy")))",
              "inheritance.scm");
  const Handle goal =
      readAtomese(s, R"((InheritanceLink (ConceptNode "ball-1") (ConceptNode "toy")))", "goal")
          .at(0);
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(goal);
  REQUIRE(proof.found);
  CHECK(std::string(proof.rootNode().rule.name) == "DeductionRule");
  // sAC = sAB sBC + (1 - sAB)(sC - sB sBC) / (1 - sB) = 0.42 + 0.4 (0.6 - 0.28) / 0.6.
  CHECK(proof.rootNode().tv.strength() == Approx(0.42 + 0.4 * 0.32 / 0.6));
  CHECK(proof.rootNode().tv.confidence() == Approx(0.9 * 0.1));
}

TEST_CASE("schematization removes the redundancy of the paper's stage-1 plan") {
  AtomSpace s;
  auto exec = [&](const char* action) {
    return s.addLink(AtomType::kExecutionLink, {s.addNode(AtomType::kGroundedSchemaNode, action),
                                                s.addNode(AtomType::kConceptNode, "Ball")});
  };
  const Handle go = exec("goto"), lift = exec("lift");
  CHECK(removeRepetition({go, lift, go, lift}) == std::vector<Handle>{go, lift});
  CHECK(removeRepetition({go, go, lift}) == std::vector<Handle>{go, lift});
  CHECK(removeRepetition({go, lift, go}) == std::vector<Handle>{go, lift, go});
}

TEST_CASE("for planning, a proof of the goal that tries no action does not count") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  // The agent holds the ball already: a stored fact.
  s.setTruthValue(test::evaluation(s, "holding", "Ball"), {1.0, 0.9});
  const Handle direct = s.addLink(AtomType::kPredictiveImplicationLink,
                                  {test::evaluation(s, "holding", "Ball"), rewardGoal(s)});
  s.setTruthValue(direct, {0.9, 0.5});  // holding alone would prove Reward, with no action
  ChainerOptions o;
  o.require_action = true;
  BackwardChainer planner(s, o);
  const ProofTree proof = planner.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto Teacher\ntry drop Ball\n");  // the rest of the fetch
  BackwardChainer prover(s);
  const ProofTree any = prover.prove(rewardGoal(s));
  REQUIRE(any.found);
  CHECK(plan(s, any).empty());
}

namespace {
// Knowledge in the form the agent mines it: tried actions and states.
const char* kTriedKnowledge = R"(
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
(EvaluationLink (stv 1 0.9) (PredicateNode "holding") (ConceptNode "Ball"))
(PredictiveImplicationLink (stv 1 0.05)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "try")
      (ExecutionLink (GroundedSchemaNode "lift") (ConceptNode "Ball")))
    (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball")))
  (EvaluationLink (PredicateNode "Reward")))
(PredictiveImplicationLink (stv 0.6 0.05)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball"))
    (EvaluationLink (PredicateNode "try")
      (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "Ball"))))
  (EvaluationLink (PredicateNode "Reward")))
)";
}  // namespace

TEST_CASE("in a SequentialAnd, what comes after a tried action is not taken from current facts") {
  AtomSpace s;
  readAtomese(s, kTriedKnowledge, "test");
  ChainerOptions o;
  o.require_action = true;
  // Holding already began: a lift now cannot be what makes it begin, so
  // the stronger implication gives no plan and the weaker one does.
  const ProofTree proof = BackwardChainer(s, o).prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try drop Ball\n");
  // An action that just failed is left out: then nothing is left to do.
  o.context.unavailable.insert(readAtomese(s, R"((EvaluationLink (PredicateNode "try")
      (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "Ball"))))",
                                           "test")
                                   .at(0));
  CHECK_FALSE(BackwardChainer(s, o).prove(rewardGoal(s)).found);
}

TEST_CASE("plans that failed count against the implication they rested on") {
  AtomSpace s;
  const auto atoms = readAtomese(s, R"(
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
(PredictiveImplicationLink (stv 0.9 0.05)
  (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "bark")))
  (EvaluationLink (PredicateNode "Reward")))
(PredictiveImplicationLink (stv 0.7 0.05)
  (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "sit")))
  (EvaluationLink (PredicateNode "Reward")))
)",
                                 "test");
  ChainerOptions o;
  o.require_action = true;
  CHECK(plan(s, BackwardChainer(s, o).prove(rewardGoal(s))) == "try bark\n");
  // About 42 observations at 0.9, then 100 failed plans: 0.9 * 42 / 142 < 0.7.
  o.context.disappointments[atoms.at(1)] = 100;
  const ProofTree proof = BackwardChainer(s, o).prove(rewardGoal(s));
  CHECK(plan(s, proof) == "try sit\n");
}

namespace {
// Knowledge in the form the agent's miner writes it: (stv s c) with c = n / (n + 800).
void load(AtomSpace& s, const std::string& atomese) {
  readAtomese(s, atomese, "test knowledge");
}

const char* kAtoms = R"(
  (EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
)";

std::string nearOf(const std::string& what) {
  return "(EvaluationLink (PredicateNode \"near\") (ListLink (ConceptNode \"me\") (ConceptNode \"" +
         what + "\")))";
}
std::string tryOf(const std::string& action, const std::string& object) {
  return "(EvaluationLink (PredicateNode \"try\") (ExecutionLink (GroundedSchemaNode \"" + action +
         "\") (ConceptNode \"" + object + "\")))";
}
const std::string kHolding = "(EvaluationLink (PredicateNode \"holding\") (ConceptNode \"X\"))";
const std::string kReward = "(EvaluationLink (PredicateNode \"Reward\"))";

std::string implication(const std::string& stv, const std::string& antecedent,
                        const std::string& consequent) {
  return "(PredictiveImplicationLink (stv " + stv + ") " + antecedent + " " + consequent + ")\n";
}
std::string seq(const std::vector<std::string>& parts) {
  std::string out = "(SequentialAndLink";
  for (const auto& p : parts) out += " " + p;
  return out + ")";
}

// How to come near things and to hold X.
std::string means() {
  return implication("0.95 0.0476", tryOf("goto", "X"), nearOf("X")) +
         implication("0.95 0.0476", tryOf("goto", "T"), nearOf("T")) +
         implication("0.9 0.0476", seq({nearOf("X"), tryOf("lift", "X")}), kHolding);
}
}  // namespace

TEST_CASE("an implication is used for what it says of the present case (ExceptionRule)") {
  // Dropping near T was rewarded 64% of 24 times, 91% of the 16 of them while holding X:
  // without holding X, (0.64 * 24 - 0.91 * 16) / 8 = 0.1 of 8.
  AtomSpace s;
  load(s, kAtoms);
  load(s, means());
  load(s, implication("0.64 0.0291262", seq({nearOf("T"), tryOf("drop", "X")}), kReward));
  load(s, implication("0.91 0.0196078", seq({kHolding, nearOf("T"), tryOf("drop", "X")}), kReward));
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto X\ntry lift X\ntry goto T\ntry drop X\n");
  bool exception = false;
  for (const auto& n : proof.nodes) {
    if (std::string(n.rule.name) != "ExceptionRule") continue;
    exception = true;
    CHECK(n.tv.strength() == Approx(0.1).margin(0.005));
    CHECK(n.tv.count() == Approx(8).margin(0.1));
  }
  CHECK(exception);
}

TEST_CASE("an index kept between searches reads the implications learned since") {
  // As above, the implication seen while holding X learned only after a first search.
  AtomSpace s;
  load(s, kAtoms);
  load(s, means());
  load(s, implication("0.64 0.0291262", seq({nearOf("T"), tryOf("drop", "X")}), kReward));
  ImplicationIndex index(s);
  const auto exceptions = [](const ProofTree& proof) {
    return std::count_if(proof.nodes.begin(), proof.nodes.end(),
                         [](const auto& n) { return std::string(n.rule.name) == "ExceptionRule"; });
  };
  const ProofTree before = BackwardChainer(s, {}, &index).prove(rewardGoal(s));
  REQUIRE(before.found);
  CHECK(plan(s, before) == "try goto T\ntry drop X\n");
  CHECK(exceptions(before) == 0);
  load(s, implication("0.91 0.0196078", seq({kHolding, nearOf("T"), tryOf("drop", "X")}), kReward));
  const ProofTree after = BackwardChainer(s, {}, &index).prove(rewardGoal(s));
  REQUIRE(after.found);
  CHECK(plan(s, after) == "try goto X\ntry lift X\ntry goto T\ntry drop X\n");
  CHECK(exceptions(after) > 0);
}

TEST_CASE("an implication whose evidence all had a condition that does not hold is not used") {
  // Every drop near T was made while holding X, and there is no way to hold X.
  AtomSpace s;
  load(s, kAtoms);
  load(s, implication("0.95 0.0476", tryOf("goto", "T"), nearOf("T")));
  load(s, implication("0.9 0.0196", seq({nearOf("T"), tryOf("drop", "X")}), kReward));
  load(s, implication("0.9 0.0196", seq({kHolding, nearOf("T"), tryOf("drop", "X")}), kReward));
  BackwardChainer chainer(s);
  CHECK_FALSE(chainer.prove(rewardGoal(s)).found);
  // Holding X now, the drop near T is the plan.
  s.setTruthValue(readAtomese(s, kHolding, "fact").at(0), {1.0, 0.9});
  BackwardChainer again(s);
  const ProofTree proof = again.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto T\ntry drop X\n");
}

TEST_CASE("an earlier state must last through the actions of the later ones (SequentialANDRule)") {
  // A stale reward for lifting X near T, and the fetch; near T rarely lasts
  // through a goto to X, holding X always lasts through a goto to T.
  AtomSpace s;
  load(s, kAtoms);
  load(s, means());
  load(s, implication("1 0.0123", seq({nearOf("T"), nearOf("X"), tryOf("lift", "X")}), kReward));
  load(s, implication("0.9 0.0244", seq({kHolding, nearOf("T"), tryOf("drop", "X")}), kReward));
  BackwardChainer before(s);
  const ProofTree stale = before.prove(rewardGoal(s));
  REQUIRE(stale.found);
  CHECK(plan(s, stale) == "try goto T\ntry goto X\ntry lift X\n");

  load(s, implication("0.05 0.0244", seq({nearOf("T"), tryOf("goto", "X")}), nearOf("T")));
  load(s, implication("1 0.0244", seq({kHolding, tryOf("goto", "T")}), kHolding));
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto X\ntry lift X\ntry goto T\ntry drop X\n");
  std::ostringstream text;
  writeTrajectory(s, proof, text);
  CHECK_THAT(text.str(), Catch::Contains("by SequentialANDRule from"));
}

TEST_CASE("a fact a later step rests on must last through the earlier steps' actions") {
  // Dropping X near T was rewarded once after T was reached first and X
  // lifted there; X is near now. Lifting it after going to T rests on "near
  // X", which rarely lasts through a goto to T: the plan lifts X first.
  AtomSpace s;
  load(s, kAtoms);
  load(s, means());
  load(s, implication("1 0.0244", seq({nearOf("T"), kHolding, tryOf("drop", "X")}), kReward));
  load(s, implication("0.9 0.0244", seq({kHolding, nearOf("T"), tryOf("drop", "X")}), kReward));
  load(s, implication("1 0.0244", seq({kHolding, tryOf("goto", "T")}), kHolding));
  ChainerOptions o;
  o.require_action = true;
  o.context.facts.insert_or_assign(readAtomese(s, nearOf("X"), "test").at(0), TruthValue(1, 0.9));
  const ProofTree unknown = BackwardChainer(s, o).prove(rewardGoal(s));
  REQUIRE(unknown.found);
  CHECK(plan(s, unknown) == "try goto T\ntry lift X\ntry drop X\n");

  load(s, implication("0.05 0.0244", seq({nearOf("X"), tryOf("goto", "T")}), nearOf("X")));
  const ProofTree proof = BackwardChainer(s, o).prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try lift X\ntry goto T\ntry drop X\n");
}

TEST_CASE("a proof found while a cycle hid an ancestor is not reused where it is not hidden") {
  // Reward through being near X (weak), or through holding X; holding X comes
  // of lifting near X, and being near X of holding it, so that the first
  // search for holding X, under 'near X', is cut off from the lift.
  AtomSpace s;
  load(s, kAtoms);
  load(s, implication("0.2 0.0588", nearOf("X"), kReward));
  load(s, implication("0.9 0.0588", kHolding, nearOf("X")));
  load(s, implication("0.9 0.0588", seq({nearOf("X"), tryOf("lift", "X")}), kHolding));
  load(s, implication("0.9 0.0588", tryOf("goto", "X"), nearOf("X")));
  load(s, implication("0.1 0.0588", tryOf("sit", "X"), kHolding));
  load(s, implication("0.9 0.0588", seq({kHolding, tryOf("drop", "X")}), kReward));
  BackwardChainer chainer(s);
  const ProofTree proof = chainer.prove(rewardGoal(s));
  REQUIRE(proof.found);
  CHECK(plan(s, proof) == "try goto X\ntry lift X\ntry drop X\n");
  CHECK(proof.rootNode().tv.strength() > 0.6);
}

TEST_CASE("a fact of the overlay holds for the search and is not written to the space") {
  AtomSpace s;
  // kTriedKnowledge without the stored fact that the ball is held.
  std::string knowledge = kTriedKnowledge;
  const std::string held =
      R"((EvaluationLink (stv 1 0.9) (PredicateNode "holding") (ConceptNode "Ball")))";
  knowledge.erase(knowledge.find(held), held.size());
  readAtomese(s, knowledge, "test");
  const Handle holding =
      readAtomese(s, R"((EvaluationLink (PredicateNode "holding") (ConceptNode "Ball")))", "test")
          .at(0);
  ChainerOptions o;
  o.require_action = true;
  // Nothing held, and nothing known brings holding about: no plan.
  CHECK_FALSE(BackwardChainer(s, o).prove(rewardGoal(s)).found);
  o.context.facts.emplace(holding, TruthValue(1.0, 0.9));
  const ProofTree proof = BackwardChainer(s, o).prove(rewardGoal(s));
  CHECK(plan(s, proof) == "try drop Ball\n");
  CHECK(s.truthValue(holding).isUnknown());
  bool fact_used = false;
  for (const ProofNode& n : proof.nodes)
    fact_used = fact_used || (n.atom == holding && n.rule == Rule::kAxiom);
  CHECK(fact_used);
}
