// Tests agent/pln/KindAbstraction and its formulas: instance implications
// generalised to their kinds, with truth values checked against hand-computed
// ones, and applied back to instances never seen, through the chainer.
#include <catch2/catch.hpp>

#include <sstream>

#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/Formulas.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld;
using namespace fetchworld::agent;
using namespace fetchworld::agent::pln;

namespace {

const std::vector<std::string> kKinds = {"person", "ball", "can", "stick", "block"};

// The kinds' properties, as agentd writes them from agent/data/prototypes.json.
const char* kKindProperties = R"(
(InheritanceLink (stv 1 0.9) (ConceptNode "ball") (ConceptNode "round"))
(InheritanceLink (stv 1 0.9) (ConceptNode "ball") (ConceptNode "spherical"))
(InheritanceLink (stv 1 0.9) (ConceptNode "ball") (ConceptNode "small"))
(InheritanceLink (stv 1 0.9) (ConceptNode "ball") (ConceptNode "liftable"))
(InheritanceLink (stv 1 0.9) (ConceptNode "can") (ConceptNode "round"))
(InheritanceLink (stv 1 0.9) (ConceptNode "can") (ConceptNode "cylindrical"))
(InheritanceLink (stv 1 0.9) (ConceptNode "can") (ConceptNode "small"))
(InheritanceLink (stv 1 0.9) (ConceptNode "can") (ConceptNode "liftable"))
(InheritanceLink (stv 1 0.9) (ConceptNode "stick") (ConceptNode "angular"))
(InheritanceLink (stv 1 0.9) (ConceptNode "stick") (ConceptNode "long"))
(InheritanceLink (stv 1 0.9) (ConceptNode "stick") (ConceptNode "small"))
(InheritanceLink (stv 1 0.9) (ConceptNode "stick") (ConceptNode "liftable"))
(InheritanceLink (stv 1 0.9) (ConceptNode "person") (ConceptNode "animate"))
(InheritanceLink (stv 1 0.9) (ConceptNode "person") (ConceptNode "tall"))
)";

std::string isA(const std::string& instance, const std::string& kind) {
  return "(InheritanceLink (stv 1 0.9) (ConceptNode \"" + instance + "\") (ConceptNode \"" + kind +
         "\"))\n";
}

std::string tryAction(const std::string& action, const std::string& object = "") {
  std::string e = "(ExecutionLink (GroundedSchemaNode \"" + action + "\")";
  if (!object.empty()) e += " (ConceptNode \"" + object + "\")";
  return "(EvaluationLink (PredicateNode \"try\") " + e + "))";
}

std::string holding(const std::string& x) {
  return "(EvaluationLink (PredicateNode \"holding\") (ConceptNode \"" + x + "\"))";
}

std::string nearMe(const std::string& x) {
  return "(EvaluationLink (PredicateNode \"near\") (ListLink (ConceptNode \"me\") (ConceptNode \"" +
         x + "\")))";
}

const std::string kReward = "(EvaluationLink (PredicateNode \"Reward\"))";

std::string predImp(const TruthValue& tv, const std::string& a, const std::string& c) {
  // (An unknown value is not written: reading it back would erase the stored one.)
  std::ostringstream s;
  s << "(PredictiveImplicationLink ";
  if (!tv.isUnknown()) s << "(stv " << tv.strength() << " " << tv.confidence() << ") ";
  s << a << " " << c << ")\n";
  return s.str();
}

// PredImp(SeqAnd(holding ball-1, near(me, person-1), try drop ball-1), Reward) <0.8, n 20>.
std::string fetchRewarded() {
  return predImp(TruthValue::fromCount(0.8, 20),
                 "(SequentialAndLink " + holding("ball-1") + nearMe("person-1") +
                     tryAction("drop", "ball-1") + ")",
                 kReward);
}

Handle atom(AtomSpace& s, const std::string& text) {
  return readAtomese(s, text, "test").at(0);
}

}  // namespace

TEST_CASE("generalisation pools the instances' evidence and discounts few instances") {
  // Two instances: <0.8, n 8> and <0.5, n 4>: s = (0.8 * 8 + 0.5 * 4) / 12 = 0.7,
  // n = 12 * 2 / (2 + 1) = 8.
  const std::vector<TruthValue> two = {TruthValue::fromCount(0.8, 8),
                                       TruthValue::fromCount(0.5, 4)};
  const TruthValue g = generalisation(two, 1.0);
  CHECK(g.strength() == Approx(0.7));
  CHECK(g.count() == Approx(8.0));
  // One instance is weak evidence for the kind: half its count.
  const TruthValue one =
      generalisation(std::vector<TruthValue>{TruthValue::fromCount(0.9, 10)}, 1.0);
  CHECK(one.strength() == Approx(0.9));
  CHECK(one.count() == Approx(5.0));
  CHECK(generalisation(std::vector<TruthValue>{}, 1.0).isUnknown());

  const std::vector<std::string> ball = {"round", "spherical", "small", "liftable"};
  const std::vector<std::string> stick = {"angular", "long", "small", "liftable"};
  const std::vector<std::string> person = {"animate", "tall"};
  CHECK(intensionalInheritance(stick, ball) == Approx(0.5));
  CHECK(intensionalInheritance(ball, ball) == Approx(1.0));
  CHECK(intensionalInheritance(person, ball) == Approx(0.0));
  CHECK(intensionalInheritance(ball, std::vector<std::string>{}) == Approx(0.0));
  // Applied at w = 0.5: <0.7, n 8> gives <0.35, n 4>; at w = 1, itself.
  const TruthValue half = kindInstantiation(g, 0.5);
  CHECK(half.strength() == Approx(0.35));
  CHECK(half.count() == Approx(4.0));
  CHECK(kindInstantiation(g, 1.0).strength() == Approx(g.strength()));
  CHECK(kindInstantiation(g, 1.0).count() == Approx(g.count()));
  CHECK(kindInstantiation(g, 0.0).isUnknown());
}

TEST_CASE("instance implications are generalised to their kinds and applied to new instances") {
  AtomSpace s;
  readAtomese(s,
              std::string(kKindProperties) + isA("ball-1", "ball") + isA("ball-3", "ball") +
                  isA("ball-2", "ball") + isA("stick-1", "stick") + isA("can-1", "can") +
                  predImp(TruthValue::fromCount(0.8, 8), tryAction("drop", "ball-1"), kReward) +
                  predImp(TruthValue::fromCount(0.5, 4), tryAction("drop", "ball-3"), kReward) +
                  // Names no instance: nothing to generalise.
                  predImp(TruthValue::fromCount(0.3, 10), tryAction("bark"), kReward),
              "kb");
  KindAbstraction kinds(kKinds);
  kinds.update(s);
  REQUIRE(kinds.implications().size() == 1);
  const KindImplication& k = kinds.implications().front();
  CHECK(shorthand(s, k.atom) == "PredImp(try drop $ball, Reward)");
  CHECK(k.instances.size() == 2);
  CHECK(k.tv.strength() == Approx(0.7));
  CHECK(k.tv.count() == Approx(8.0));

  const Handle ball1 = s.findNode(AtomType::kConceptNode, "ball-1");
  const Handle ball2 = s.findNode(AtomType::kConceptNode, "ball-2");
  const Handle stick1 = s.findNode(AtomType::kConceptNode, "stick-1");
  const Handle can1 = s.findNode(AtomType::kConceptNode, "can-1");
  const Handle drop_ball2 = atom(s, predImp({}, tryAction("drop", "ball-2"), kReward));
  const Handle drop_ball1 = atom(s, predImp({}, tryAction("drop", "ball-1"), kReward));
  const Handle drop_stick = atom(s, predImp({}, tryAction("drop", "stick-1"), kReward));
  const Handle drop_can = atom(s, predImp({}, tryAction("drop", "can-1"), kReward));

  SECTION("a new ball: the kind's value in full; a known ball keeps its own") {
    Overlay o;
    CHECK(kinds.instantiate(s, {ball1, ball2}, {}, o) == 1);
    REQUIRE(o.facts.count(drop_ball2));
    CHECK(o.facts.at(drop_ball2).strength() == Approx(0.7));
    CHECK(o.facts.at(drop_ball2).count() == Approx(8.0));
    CHECK(o.instantiations.at(drop_ball2).kind_level == k.atom);
    CHECK(!o.facts.count(drop_ball1));
    CHECK(kinds.sourceOf(drop_ball2) == &k);
  }
  SECTION("no ball at hand: kinds like it, in part; a can more than a stick") {
    Overlay o;
    CHECK(kinds.instantiate(s, {stick1, can1}, {}, o) == 2);
    REQUIRE(o.facts.count(drop_stick));
    CHECK(o.facts.at(drop_stick).strength() == Approx(0.35));
    CHECK(o.facts.at(drop_stick).count() == Approx(4.0));
    REQUIRE(o.facts.count(drop_can));
    CHECK(o.facts.at(drop_can).strength() == Approx(0.7 * 0.75));
    CHECK(o.facts.at(drop_can).count() == Approx(8 * 0.75));
  }
  SECTION("a ball beside the can: not the can") {
    Overlay o;
    kinds.instantiate(s, {can1, ball2}, {}, o);
    CHECK(o.facts.count(drop_ball2));
    CHECK(!o.facts.count(drop_can));
  }
  SECTION("not to instances of a kind the outcomes tell apart") {
    const Handle punishment = atom(s, "(EvaluationLink (PredicateNode \"Punishment\"))");
    const Handle reward = atom(s, kReward);
    readAtomese(s,
                predImp(TruthValue::fromCount(0.9, 5), tryAction("lift", "ball-2"),
                        "(EvaluationLink (PredicateNode \"Punishment\"))"),
                "kb");
    kinds.update(s);  // (what instantiate knows of instances)
    // ball-1 is rewarded, ball-2 punished: what is known of ball-1 is not for ball-2.
    Overlay o;
    CHECK(kinds.instantiate(s, {ball1, ball2}, {reward, punishment}, o) == 0);
    CHECK(!o.facts.count(drop_ball2));
    // Without ball-1 at hand nothing tells them apart.
    Overlay alone;
    CHECK(kinds.instantiate(s, {ball2}, {reward, punishment}, alone) == 1);
    CHECK(alone.facts.count(drop_ball2));
  }
  SECTION("beside a ball it came from, not to a ball that looks different") {
    // ball-1 and ball-3 are red, ball-2 blue (as perception would say).
    const Handle ball3 = s.findNode(AtomType::kConceptNode, "ball-3");
    const auto red = [&](Handle x) { return x == ball1 || x == ball3; };
    const KindAbstraction::LooksAlike same_colour = [&](Handle a, Handle b) {
      return red(a) == red(b);
    };
    Overlay o;
    CHECK(kinds.instantiate(s, {ball1, ball2}, {}, o, same_colour) == 0);
    CHECK(!o.facts.count(drop_ball2));
    // Where none it came from is at hand, to any ball: transfer.
    Overlay elsewhere;
    CHECK(kinds.instantiate(s, {ball2}, {}, elsewhere, same_colour) == 1);
    CHECK(elsewhere.facts.count(drop_ball2));
    // A blue one beside a blue one it came from: yes.
    readAtomese(s,
                isA("ball-4", "ball") +
                    predImp(TruthValue::fromCount(0.6, 6), tryAction("drop", "ball-4"), kReward),
                "kb");
    kinds.update(s);
    const Handle ball4 = s.findNode(AtomType::kConceptNode, "ball-4");
    const KindAbstraction::LooksAlike blue_pair = [&](Handle a, Handle b) {
      const auto blue = [&](Handle x) { return x == ball2 || x == ball4; };
      return blue(a) == blue(b);
    };
    Overlay pair;
    CHECK(kinds.instantiate(s, {ball4, ball2}, {}, pair, blue_pair) == 1);
    CHECK(pair.facts.count(drop_ball2));
  }
  SECTION("an application that disappoints counts against the kind-level implication") {
    Overlay o;
    kinds.instantiate(s, {ball2}, {}, o);
    kinds.disappointed(drop_ball2);
    kinds.update(s);
    // <0.7, n 8> revised with one failure: s = 5.6 / 9.
    CHECK(kinds.implications().front().tv.strength() == Approx(5.6 / 9));
    CHECK(kinds.implications().front().failures == 1.0);
    // ...and that application once more: <5.6 / 9, n 9> and one failure: s = 5.6 / 10.
    Overlay again;
    kinds.instantiate(s, {ball2}, {}, again);
    CHECK(again.facts.at(drop_ball2).strength() == Approx(0.56));
  }
}

TEST_CASE("the chainer plans fetch for a new ball and a new person from kind-level knowledge") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_AGENT_DATA_DIR "/action-axioms.scm");
  const TruthValue seen = TruthValue::fromCount(0.9, 20);
  readAtomese(
      s,
      std::string(kKindProperties) + isA("ball-1", "ball") + isA("person-1", "person") +
          isA("ball-2", "ball") + isA("person-2", "person") +
          predImp(seen, tryAction("goto", "ball-1"), nearMe("ball-1")) +
          predImp(seen,
                  "(SequentialAndLink " + nearMe("ball-1") + tryAction("lift", "ball-1") + ")",
                  holding("ball-1")) +
          predImp(seen, tryAction("goto", "person-1"), nearMe("person-1")) +
          predImp(seen,
                  "(SequentialAndLink " + holding("ball-1") + tryAction("goto", "person-1") + ")",
                  holding("ball-1")) +
          fetchRewarded(),
      "kb");
  KindAbstraction kinds(kKinds);
  kinds.update(s);
  CHECK(kinds.implications().size() == 5);
  ChainerOptions options;
  options.require_action = true;
  const Handle ball2 = s.findNode(AtomType::kConceptNode, "ball-2");
  const Handle person2 = s.findNode(AtomType::kConceptNode, "person-2");
  CHECK(kinds.instantiate(s, {ball2, person2}, {}, options.context) == 5);
  // Nothing can be done with ball-1 and person-1: they are not at hand.
  CHECK(kinds.leaveOutAbsent(s, {ball2, person2}, "try", options.context) == 4);
  CHECK(options.context.unavailable.count(atom(s, tryAction("lift", "ball-1"))));
  BackwardChainer chainer(s, options);
  const ProofTree proof = chainer.prove(atom(s, kReward));
  REQUIRE(proof.found);
  CHECK(schematize(s, proof).toString() ==
        "try goto ball-2\ntry lift ball-2\ntry goto person-2\ntry drop ball-2\n");
  std::ostringstream trajectory;
  writeTrajectory(s, proof, trajectory);
  INFO(trajectory.str());
  // From the instance to the kind and back: the kind-level value, halved in count (one instance).
  CHECK(trajectory.str().find(
            "PredImp(SeqAnd(holding ball-2, near(me, person-2), try drop ball-2), Reward) <0.80, "
            "0.012> [2] by KindInstantiationRule from") != std::string::npos);
  CHECK(trajectory.str().find("PredImp(SeqAnd(holding $ball, near(me, $person), try drop $ball), "
                              "Reward) <0.80, 0.012> [3] by GeneralisationRule from") !=
        std::string::npos);
  CHECK(trajectory.str().find("InheritanceLink(ball-2, ball) <1.00, 0.9> (axiom)") !=
        std::string::npos);
  // Without the kind-level knowledge nothing is known of ball-2.
  options.context.facts.clear();
  options.context.instantiations.clear();
  BackwardChainer alone(s, options);
  CHECK(!alone.prove(atom(s, kReward)).found);
}

TEST_CASE("kind-level knowledge in OpenCog's forms is read, and planned with") {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_AGENT_DATA_DIR "/action-axioms.scm");
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb-opencog.scm");
  KindAbstraction kinds(kKinds);
  kinds.update(s);
  REQUIRE(kinds.implications().size() == 2);
  CHECK(shorthand(s, kinds.implications()[0].atom) ==
        "PredImp(try goto $person, near(me, $person))");
  CHECK(shorthand(s, kinds.implications()[1].atom) ==
        "Imp(SeqAnd(holding $ball, near(me, $person), try drop $ball), Reward)");
  CHECK(kinds.implications()[1].tv.strength() == Approx(0.9));
  ChainerOptions options;
  options.require_action = true;
  const Handle ball = s.findNode(AtomType::kConceptNode, "ball-7");
  const Handle person = s.findNode(AtomType::kConceptNode, "person-7");
  CHECK(kinds.instantiate(s, {ball, person}, {}, options.context) == 2);
  BackwardChainer chainer(s, options);
  const ProofTree proof = chainer.prove(atom(s, kReward));
  REQUIRE(proof.found);
  CHECK(schematize(s, proof).toString() == "try goto person-7\ntry drop ball-7\n");
  // The SetLink is unordered, the AtTimeLink kept as written.
  CHECK(s.findLink(AtomType::kSetLink, {s.findNode(AtomType::kConceptNode, "red things"),
                                        s.findNode(AtomType::kConceptNode, "toys")}));
  CHECK(!s.ofType(AtomType::kAtTimeLink).empty());
}

TEST_CASE("a kind-level implication written in OpenCog's form reads back the same") {
  AtomSpace s;
  readAtomese(s,
              std::string(kKindProperties) + isA("ball-1", "ball") + isA("person-1", "person") +
                  fetchRewarded(),
              "kb");
  KindAbstraction kinds(kKinds);
  kinds.update(s);
  REQUIRE(kinds.implications().size() == 1);
  const std::string text = KindAbstraction::scopedAtomese(s, kinds.implications().front());
  INFO(text);
  CHECK(text.rfind("(PredictiveImplicationScopeLink (stv 0.8 ", 0) == 0);
  AtomSpace t;
  readAtomese(t, text, "scoped");
  KindAbstraction again(kKinds);
  again.update(t);
  REQUIRE(again.implications().size() == 1);
  CHECK(shorthand(t, again.implications().front().atom) ==
        shorthand(s, kinds.implications().front().atom));
  CHECK(again.implications().front().tv == kinds.implications().front().tv);
}

TEST_CASE("the forms that are not supported are refused, naming the form and where") {
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"(TypedVariableLink (VariableNode \"$X\"))",
       "bad.scm:1:2: TypedVariableLink takes a VariableNode and a TypeNode"},
      {"(ImplicationScopeLink (VariableList (VariableNode \"$X\")) (ConceptNode \"a\"))",
       "bad.scm:1:2: ImplicationScopeLink takes variables (a VariableList), then P and Q"},
      {"(PredictiveImplicationScopeLink (VariableNode \"$X\") (ConceptNode \"a\") (ConceptNode "
       "\"b\") (ConceptNode \"c\"))",
       "bad.scm:1:2: PredictiveImplicationScopeLink takes variables (a VariableList), a "
       "TimeNode lag, then P and Q"},
      {"(AtTimeLink (ConceptNode \"a\") (ConceptNode \"b\"))",
       "bad.scm:1:2: AtTimeLink takes a TimeNode, then the atom"},
      {"  (VariableList (ConceptNode \"a\"))",
       "bad.scm:1:4: VariableList takes VariableNodes and TypedVariableLinks"},
      {"(ImplicationLink (ConceptNode \"a\"))", "bad.scm:1:2: ImplicationLink takes two atoms"},
      {"(LambdaLink (VariableNode \"$X\") (ConceptNode \"a\"))",
       "bad.scm:1:2: unknown atom type 'LambdaLink'"},
  };
  for (const auto& [text, error] : refused) {
    AtomSpace s;
    CHECK_THROWS_WITH(readAtomese(s, text, "bad.scm"), error);
  }
}
