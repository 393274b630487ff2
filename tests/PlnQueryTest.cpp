// PLN as a reasoner: whole inferences over knowledge a user writes, each
// conclusion's truth value hand-computed from the formulas (PLN book, 2008;
// the choices of agent/pln/Formulas.h), through the library and through the
// pln-query executable alike.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>

#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "agent/pln/rules/Rules.h"

using namespace fetchworld;
using namespace fetchworld::agent;
using namespace fetchworld::agent::pln;

namespace {

// The issue's knowledge base: two inheritances and a conjunction with its own value.
const char* kAbc = R"(
(InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "b") (ConceptNode "c"))
(AndLink (stv 1 0.9) (PredicateNode "A") (PredicateNode "B"))
)";

struct Answer {
  bool found = false;
  TruthValue tv;
  Rule rule = Rule::kAxiom;
  std::string trajectory;
  std::size_t alternatives = 0;
};

Answer ask(const std::string& kb, const std::string& target, const std::string& rules = "all",
           ChainerOptions o = ChainerOptions::query()) {
  AtomSpace space;
  readAtomese(space, kb, "kb");
  const Handle t = readAtomese(space, target, "target").at(0);
  const std::vector<rules::RuleStep> chosen = rules::selectRules(rules);
  o.rule_set = &chosen;
  BackwardChainer chainer(space, o);
  const ProofTree proof = chainer.prove(t);
  Answer a;
  a.found = proof.found;
  if (!proof.found) return a;
  a.tv = proof.rootNode().tv;
  a.rule = proof.rootNode().rule;
  a.trajectory = trajectoryText(space, proof);
  a.alternatives = proof.alternatives.size();
  return a;
}

void checkTv(const TruthValue& tv, double s, double c) {
  CHECK(tv.strength() == Approx(s).margin(1e-9));
  CHECK(tv.confidence() == Approx(c).margin(1e-9));
}

}  // namespace

TEST_CASE("without revision the best proof alone stands, as the planner keeps it") {
  // docs/pln-examples/revision.scm, revised: <0.725, 0.78125>; the deduction alone: <0.8125, 0.72>.
  std::ifstream in(FETCHWORLD_SOURCE_DIR "/docs/pln-examples/revision.scm");
  const std::string kb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ChainerOptions best_only = ChainerOptions::query();
  best_only.revise_stored = false;
  const Answer b =
      ask(kb, R"((InheritanceLink (ConceptNode "a") (ConceptNode "c")))", "all", best_only);
  REQUIRE(b.found);
  CHECK(std::string(b.rule.name) == "DeductionRule");
  checkTv(b.tv, 0.8125, 0.72);
}

TEST_CASE("a plan's target must still be derived") {
  ChainerOptions planning;  // agentd's defaults
  const Answer a =
      ask(kAbc, R"((InheritanceLink (ConceptNode "a") (ConceptNode "b")))", "planning", planning);
  CHECK_FALSE(a.found);
}

TEST_CASE("no inversion of a link the term probabilities rule out") {
  // sAB = 0.6 > sB / sA = 0.125: no such probabilities; nothing is concluded.
  const char* bad = R"(
(ConceptNode "a" (stv 0.8 0.9))
(ConceptNode "b" (stv 0.1 0.9))
(InheritanceLink (stv 0.6 0.9) (ConceptNode "a") (ConceptNode "b")))";
  CHECK_FALSE(
      ask(bad, R"((InheritanceLink (ConceptNode "b") (ConceptNode "a")))", "axiom,inversion")
          .found);
}

TEST_CASE("Not from what it negates, and no Or with a disjunct nothing is known of") {
  const char* kb = R"(
(PredicateNode "A" (stv 0.3 0.9))
(PredicateNode "B" (stv 0.4 0.8)))";
  const Answer a = ask(kb, R"((NotLink (PredicateNode "A")))");
  REQUIRE(a.found);
  CHECK(std::string(a.rule.name) == "NOTRule");
  checkTv(a.tv, 0.7, 0.9);
  // The unknown one could be the one that holds.
  CHECK_FALSE(ask(kb, R"((OrLink (PredicateNode "A") (PredicateNode "D")))").found);
}

TEST_CASE("a deduction chain of 100 links") {
  std::string kb;
  for (int i = 0; i < 100; ++i) {
    kb += "(InheritanceLink (stv 0.95 0.9) (ConceptNode \"n" + std::to_string(i) +
          "\") (ConceptNode \"n" + std::to_string(i + 1) + "\"))\n";
  }
  const Answer a = ask(kb, R"((InheritanceLink (ConceptNode "n0") (ConceptNode "n100")))");
  REQUIRE(a.found);
  CHECK(std::string(a.rule.name) == "DeductionRule");
  // From the far end: s_k = deduction(0.95, s_{k+1}) with every term at 0.2.
  TruthValue tv(0.95, 0.9);
  for (int i = 0; i < 99; ++i) tv = *deduction(TruthValue(0.95, 0.9), tv, 0.2, 0.2, 0.2, 0.9);
  checkTv(a.tv, tv.strength(), tv.confidence());
}

TEST_CASE("all proofs to a depth, and a depth that is too shallow") {
  // a->c by deduction through b, and by abduction through d (a->d, c->d).
  const std::string kb = std::string(kAbc) + R"(
(InheritanceLink (stv 0.7 0.8) (ConceptNode "a") (ConceptNode "d"))
(InheritanceLink (stv 0.6 0.8) (ConceptNode "c") (ConceptNode "d")))";
  ChainerOptions o = ChainerOptions::query();
  o.all_proofs = true;
  const Answer a = ask(kb, R"((InheritanceLink (ConceptNode "a") (ConceptNode "c")))", "all", o);
  REQUIRE(a.found);
  CHECK(a.alternatives >= 2);
  // a->b->c needs b->c proved one goal down; a chain of three links two.
  std::string chain = R"((InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "b") (ConceptNode "c"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "c") (ConceptNode "e")))";
  o = ChainerOptions::query();
  o.max_depth = 1;
  CHECK_FALSE(
      ask(chain, R"((InheritanceLink (ConceptNode "a") (ConceptNode "e")))", "all", o).found);
  o.max_depth = 2;
  CHECK(ask(chain, R"((InheritanceLink (ConceptNode "a") (ConceptNode "e")))", "all", o).found);
}

TEST_CASE("an unknown rule is named with the known ones") {
  try {
    rules::selectRules("deduction,telepathy");
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("telepathy") != std::string::npos);
    CHECK(what.find("inversion") != std::string::npos);
  }
  CHECK(rules::ruleIds(rules::selectRules("planning")) == rules::ruleIds(rules::planningRules()));
}

// docs/pln-examples/*.scm: an example per rule, each with its target, the
// rules to use (default all) and the expected rule and truth value in its
// opening comments; answered the same through the library and pln-query.
TEST_CASE(
    "every example of docs/pln-examples gives its stated conclusion, in the library and "
    "pln-query") {
  std::size_t examples = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(FETCHWORLD_SOURCE_DIR "/docs/pln-examples")) {
    std::ifstream in(entry.path());
    const std::string kb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto field = [&](const std::string& name) {
      const std::size_t at = kb.find("; " + name + ": ");
      if (at == std::string::npos) return std::string();
      const std::size_t from = at + name.size() + 4;
      return kb.substr(from, kb.find('\n', from) - from);
    };
    const std::string target = field("target"), rules = field("rules");
    std::istringstream expect(field("expect"));
    std::string rule;
    double s = -1, c = -1;
    expect >> rule >> s >> c;
    INFO(entry.path().string());
    REQUIRE(!target.empty());
    REQUIRE(c >= 0);
    const Answer a = ask(kb, target, rules.empty() ? "all" : rules);
    REQUIRE(a.found);
    CHECK(ruleName(a.rule) == rule);
    checkTv(a.tv, s, c);

    std::string command = std::string(FETCHWORLD_PLN_QUERY_EXE) + " --kb " + entry.path().string() +
                          " --target '" + target + "'";
    if (!rules.empty()) command += " --rules " + rules;
    std::unique_ptr<FILE, int (*)(FILE*)> out(popen((command + " 2>&1").c_str(), "r"), pclose);
    REQUIRE(out);
    std::string text;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), out.get())) text += buffer.data();
    INFO(text);
    CHECK(text.find("result: ") != std::string::npos);
    CHECK(text.find("trajectory:\n" + a.trajectory) != std::string::npos);
    ++examples;
  }
  CHECK(examples >= 16);
}
