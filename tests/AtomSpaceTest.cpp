// Tests agent/atoms/AtomSpace and Atomese text I/O.
#include <catch2/catch.hpp>

#include <cstdio>
#include <functional>
#include <random>
#include <span>
#include <sstream>
#include <vector>

#include "agent/atoms/Atomese.h"
#include "common/ConfigReader.h"

using namespace fetchworld::agent;

TEST_CASE("atoms are unique by type and name, or type and outgoing set") {
  AtomSpace s;
  const Handle ball = s.addNode(AtomType::kConceptNode, "Ball");
  CHECK(s.addNode(AtomType::kConceptNode, "Ball") == ball);
  CHECK(s.addNode(AtomType::kPredicateNode, "Ball") != ball);
  const Handle holding = s.addNode(AtomType::kPredicateNode, "holding");
  const Handle e = s.addLink(AtomType::kEvaluationLink, {holding, ball});
  CHECK(s.addLink(AtomType::kEvaluationLink, {holding, ball}) == e);
  CHECK(s.addLink(AtomType::kListLink, {holding, ball}) != e);
  CHECK(s.addLink(AtomType::kEvaluationLink, {ball, holding}) != e);  // ordered
  CHECK(s.findLink(AtomType::kEvaluationLink, {holding, ball}) == e);
  CHECK_FALSE(s.findNode(AtomType::kConceptNode, "Teacher"));
  REQUIRE(s.incoming(ball).size() == 3);
  CHECK(s.ofType(AtomType::kEvaluationLink).size() == 2);
  CHECK(s.truthValue(e).isUnknown());
  s.setTruthValue(e, {0.9, 0.1});
  CHECK(s.truthValue(e).strength() == Approx(0.9));
  CHECK_FALSE(s.hasVariables(e));
  const Handle x = s.addNode(AtomType::kVariableNode, "$X");
  CHECK(s.hasVariables(s.addLink(AtomType::kListLink, {s.addLink(AtomType::kListLink, {x})})));
  CHECK_THROWS_AS(s.addLink(AtomType::kConceptNode, {ball}), std::invalid_argument);
  CHECK_THROWS_AS(s.addLink(AtomType::kListLink, {Handle(999)}), std::invalid_argument);
}

TEST_CASE("a link is found by its outgoing set however it is given") {
  AtomSpace s;
  const Handle a = s.addNode(AtomType::kConceptNode, "a");
  const Handle b = s.addNode(AtomType::kConceptNode, "b");
  const Handle seq = s.addLink(AtomType::kSequentialAndLink, {a, b});
  const Handle both = s.addLink(AtomType::kAndLink, {b, a});
  const std::vector<Handle> ab = {a, b};
  CHECK(s.findLink(AtomType::kSequentialAndLink, ab) == seq);
  CHECK(s.findLink(AtomType::kSequentialAndLink, std::span<const Handle>(ab)) == seq);
  CHECK(s.findLink(AtomType::kSequentialAndLink, {b, a}) == Handle());  // ordered
  CHECK(s.findLink(AtomType::kAndLink, {a, b}) == both);                // unordered
  CHECK(s.findLink(AtomType::kSequentialAndLink, {a}) == Handle());
  CHECK(s.findLink(AtomType::kSequentialAndLink, {a, Handle(999)}) == Handle());
}

TEST_CASE("the atoms with variables ever given a truth value are listed in insertion order") {
  AtomSpace s;
  const Handle x = s.addNode(AtomType::kVariableNode, "$X");
  const Handle p = s.addNode(AtomType::kPredicateNode, "p");
  const Handle px = s.addLink(AtomType::kEvaluationLink, {p, x});
  const Handle lx = s.addLink(AtomType::kListLink, {x});
  const Handle ground = s.addLink(AtomType::kEvaluationLink, {p, p});
  CHECK(s.withVariablesValued().empty());
  s.setTruthValue(lx, {1.0, 0.9});
  s.setTruthValue(ground, {1.0, 0.9});  // (no variable: not listed)
  s.setTruthValue(px, TruthValue::unknown());
  CHECK(s.withVariablesValued() == std::vector<Handle>{lx});
  s.setTruthValue(px, {0.5, 0.5});
  s.setTruthValue(lx, {0.2, 0.5});  // (listed once)
  CHECK(s.withVariablesValued() == std::vector<Handle>{px, lx});
}

TEST_CASE("Atomese text in OpenCog's form is read and written") {
  AtomSpace s;
  const auto top = readAtomese(s, R"(
    ; a comment
    (PredictiveImplicationLink (stv 0.8 0.0099)
      (SequentialAndLink
        (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball" (stv 1 0.5)))
        (EvaluationLink (PredicateNode "done")
          (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "Ball"))))
      (EvaluationLink (PredicateNode "Reward")))
  )");
  REQUIRE(top.size() == 1);
  CHECK(s.type(top[0]) == AtomType::kPredictiveImplicationLink);
  CHECK(s.truthValue(top[0]).strength() == Approx(0.8));
  CHECK(s.truthValue(top[0]).confidence() == Approx(0.0099));
  CHECK(s.truthValue(s.findNode(AtomType::kConceptNode, "Ball")).confidence() == Approx(0.5));
  CHECK(toAtomese(s, s.findNode(AtomType::kConceptNode, "Ball")) ==
        "(ConceptNode \"Ball\" (stv 1 0.5))");
  const std::string line = toAtomese(s, top[0]);
  CHECK(line.rfind("(PredictiveImplicationLink (stv 0.8 0.0099) (SequentialAndLink", 0) == 0);
  CHECK_THAT(line, Catch::EndsWith("(EvaluationLink (PredicateNode \"Reward\")))"));
  // Reading what was written gives the same atom.
  AtomSpace t;
  const auto again = readAtomese(t, line);
  CHECK(toAtomese(t, again[0]) == line);
  CHECK(toAtomese(s, top[0], 0).find("\n  (SequentialAndLink") != std::string::npos);
}

TEST_CASE("Atomese parse errors name the line and column") {
  AtomSpace s;
  CHECK_THROWS_WITH(readAtomese(s, "(ConceptNode \"a\")\n  (ConeptNode \"b\")", "kb.scm"),
                    "kb.scm:2:4: unknown atom type 'ConeptNode'");
  CHECK_THROWS_WITH(readAtomese(s, "(ListLink (ConceptNode \"a\")", "kb.scm"),
                    Catch::StartsWith("kb.scm:1:") && Catch::Contains("end of the text"));
  CHECK_THROWS_WITH(readAtomese(s, "(ConceptNode \"a\" (stv 2 0.5))", "kb.scm"),
                    "kb.scm:1:23: stv strength and confidence must be in [0, 1]");
  CHECK_THROWS_WITH(readAtomese(s, "(ConceptNode \"a\" (stv x 0.5))", "kb.scm"),
                    "kb.scm:1:23: expected a number, found 'x'");
  CHECK_THROWS_WITH(readAtomese(s, "(ConceptNode \"unterminated)", "kb.scm"),
                    Catch::Contains("unterminated string"));
  CHECK_THROWS_WITH(readAtomese(s, "(ListLink)", "kb.scm"),
                    "kb.scm:1:2: a link needs at least one outgoing atom");
  CHECK_THROWS_WITH(loadAtomeseFile(s, "/no/such.scm"), Catch::StartsWith("/no/such.scm"));
  CHECK_THROWS_WITH(readAtomese(s, "(ConceptNode \"a\" (stv nan nan))", "kb.scm"),
                    "kb.scm:1:23: stv strength and confidence must be in [0, 1]");
  // A directory is bad input, as a bad config file is (ConfigError: exit 2 in the executables).
  CHECK_THROWS_AS(loadAtomeseFile(s, "/tmp"), fetchworld::ConfigError);
  CHECK_THROWS_WITH(loadAtomeseFile(s, "/tmp"), "/tmp: is a directory, not a file");
  // 50,000 nested links once overflowed the stack (SIGSEGV).
  std::string deep;
  for (int i = 0; i < 50000; ++i) deep += "(ListLink ";
  deep += "(ConceptNode \"x\")";
  deep += std::string(50000, ')');
  CHECK_THROWS_WITH(readAtomese(s, deep, "deep.scm"),
                    "deep.scm:1:10002: atoms nested deeper than 1000 levels");
}

TEST_CASE(
    "dumping and reloading 10,000 atoms gives the same atoms and truth values, less those that say "
    "nothing") {
  AtomSpace s;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Handle> pool;
  const AtomType node_types[] = {AtomType::kConceptNode, AtomType::kPredicateNode,
                                 AtomType::kGroundedSchemaNode, AtomType::kNumberNode};
  const AtomType link_types[] = {AtomType::kEvaluationLink, AtomType::kListLink,
                                 AtomType::kSequentialAndLink, AtomType::kPredictiveImplicationLink,
                                 AtomType::kExecutionLink};
  while (s.size() < 10000) {
    Handle h;
    if (pool.size() < 50 || unit(rng) < 0.3) {
      h = s.addNode(node_types[rng() % 4], "n \"quoted\" \\ " + std::to_string(rng() % 5000));
    } else {
      std::vector<Handle> out;
      const AtomType type = link_types[rng() % 5];
      // (An implication has two sides: the reader refuses another arity.)
      const std::size_t n = type == AtomType::kPredictiveImplicationLink ? 2 : 1 + rng() % 3;
      for (std::size_t k = 0; k < n; ++k) out.push_back(pool[rng() % pool.size()]);
      h = s.addLink(type, out);
    }
    if (unit(rng) < 0.7) s.setTruthValue(h, {unit(rng), unit(rng) * 0.99});
    pool.push_back(h);
  }
  const std::string path = "/tmp/fetchworld-atomese-roundtrip.scm";
  saveAtomeseFile(s, path);
  AtomSpace t;
  loadAtomeseFile(t, path);
  std::remove(path.c_str());
  // Every atom comes back but those with no truth value in them, nor above
  // them in another that has one: they say nothing and are not written.
  std::vector<char> says(s.size(), 0);
  std::function<bool(Handle)> hasValue = [&](Handle a) {
    bool any = !s.truthValue(a).isUnknown();
    for (Handle o : s.outgoing(a)) any = hasValue(o) || any;
    return any;
  };
  std::function<void(Handle)> mark = [&](Handle a) {
    says[a.index()] = 1;
    for (Handle o : s.outgoing(a)) mark(o);
  };
  std::size_t silent = 0;
  for (Handle h : s.all()) {
    if (s.incoming(h).empty() && hasValue(h)) mark(h);
  }
  for (Handle h : s.all()) silent += !says[h.index()];
  CHECK(silent > 0);  // (the test makes some)
  REQUIRE(t.size() == s.size() - silent);
  for (Handle h : s.all()) {
    // Find the same atom in t by structure, then compare truth values exactly.
    std::function<Handle(Handle)> find = [&](Handle a) -> Handle {
      if (s.isNode(a)) return t.findNode(s.type(a), s.name(a));
      std::vector<Handle> out;
      for (Handle o : s.outgoing(a)) out.push_back(find(o));
      return t.findLink(s.type(a), out);
    };
    const Handle same = find(h);
    REQUIRE(same.valid() == (says[h.index()] == 1));
    if (same.valid()) CHECK(t.truthValue(same) == s.truthValue(h));
  }
}
