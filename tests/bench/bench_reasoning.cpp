// bench-reasoning: speed of the AtomSpace and the backward chainer. Prints
// atoms inserted per second, and the time and chainer steps to find the fetch
// plan in the paper's knowledge base alone and padded with irrelevant atoms
// and distractor implications; and a decision with knowledge agentd learned
// in the default room (tests/data/fetch-learned-kb.scm), for the objects it
// learned about and, with kind-level knowledge, for new ones. And PLN
// queries of a user's knowledge (pln-query's rules and options): a
// deduction chain of 100 links, and a taxonomy of 10^5 inheritance links
// asked from a leaf to the root, from the root to a leaf, and across a
// random graph of as many links.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "KnowledgeBases.h"
#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/perception/Prototypes.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/rules/Rules.h"

using namespace fetchworld;
using namespace fetchworld::agent;
using Clock = std::chrono::steady_clock;

namespace {

double insertRate(int count) {
  AtomSpace s;
  const auto start = Clock::now();
  test::addIrrelevantAtoms(s, count, 7);
  return count / std::chrono::duration<double>(Clock::now() - start).count();
}

void planIn(const char* label, int irrelevant, int distractors) {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-kb.scm");
  if (irrelevant > 0) test::addIrrelevantAtoms(s, irrelevant, 1);
  if (distractors > 0) test::addDistractors(s, distractors, 2);
  const Handle reward =
      s.addLink(AtomType::kEvaluationLink, {s.addNode(AtomType::kPredicateNode, "Reward")});
  std::vector<double> times;
  std::size_t steps = 0;
  bool right = true;
  for (int run = 0; run < 21; ++run) {
    pln::BackwardChainer chainer(s);
    const auto start = Clock::now();
    const pln::ProofTree proof = chainer.prove(reward);
    const pln::Schema plan = pln::schematize(s, proof);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    steps = chainer.stats().steps;
    right = right &&
            plan.toString() == "try goto Ball\ntry lift Ball\ntry goto Teacher\ntry drop Ball\n";
  }
  std::sort(times.begin(), times.end());
  std::printf("%-44s %9zu atoms %10.3f ms (median of 21, max %.3f) %6zu steps  plan %s\n", label,
              s.size(), times[times.size() / 2], times.back(), steps, right ? "right" : "WRONG");
}

// Backward chaining to Reward through a chain of `length` actions
// (test::addActionChain) must find all `length` steps.
void chainOf(int length) {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_AGENT_DATA_DIR "/action-axioms.scm");
  const Handle reward = test::addActionChain(s, length);
  pln::ChainerOptions options;
  options.max_steps = 100000000;
  options.max_seconds = 1e9;
  pln::BackwardChainer chainer(s, options);
  const auto start = Clock::now();
  const pln::ProofTree proof = chainer.prove(reward);
  const pln::Schema plan = pln::schematize(s, proof);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::printf("chain of %5d actions %10.3f ms  %8.4f ms per action  %7zu steps  plan %s\n", length,
              ms, ms / length, chainer.stats().steps,
              static_cast<int>(plan.steps.size()) == length ? "right" : "WRONG");
}

// One decision as agentd makes it: kind-level knowledge re-derived and
// applied to the objects at hand, then the chainer and the schematizer.
void decide(const char* label, const std::string& suffix) {
  AtomSpace s;
  loadAtomeseFile(s, FETCHWORLD_AGENT_DATA_DIR "/action-axioms.scm");
  loadAtomeseFile(s, FETCHWORLD_TEST_DATA_DIR "/fetch-learned-kb.scm");
  const PrototypeSet prototypes = PrototypeSet::load(FETCHWORLD_AGENT_DATA_DIR "/prototypes.json");
  addKindProperties(s, prototypes);
  std::vector<Handle> at_hand;
  for (const char* kind : {"ball", "person", "crate", "block", "can"}) {
    const Handle x = s.addNode(AtomType::kConceptNode, std::string(kind) + suffix);
    const Handle is =
        s.addLink(AtomType::kInheritanceLink, {x, s.addNode(AtomType::kConceptNode, kind)});
    s.setTruthValue(is, {1.0, 0.9});
    at_hand.push_back(x);
  }
  const Handle reward =
      s.addLink(AtomType::kEvaluationLink, {s.addNode(AtomType::kPredicateNode, "Reward")});
  pln::KindAbstraction kinds(prototypes.kinds());
  std::vector<double> times;
  std::string plan;
  std::size_t applied = 0;
  for (int run = 0; run < 21; ++run) {
    const auto start = Clock::now();
    pln::ChainerOptions o;
    o.require_action = true;
    kinds.update(s);
    applied = kinds.instantiate(s, at_hand, {reward}, o.context);
    kinds.leaveOutAbsent(s, at_hand, o.action_predicate, o.context);
    pln::BackwardChainer chainer(s, o);
    plan = pln::schematize(s, chainer.prove(reward)).toString();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  // The plan, on one line: which it is depends on near ties of evidence.
  std::replace(plan.begin(), plan.end(), '\n', ';');
  std::printf("%-44s %9zu atoms %10.3f ms (median of 21, max %.3f) %4zu applied  plan %s\n", label,
              s.size(), times[times.size() / 2], times.back(), applied, plan.c_str());
}

}  // namespace

// A PLN query (ChainerOptions::query(), every rule) of `target` in a space
// built anew by `build` for each of 21 runs; prints the median and max time.
template <typename Build>
void query(const char* label, Build build) {
  std::vector<double> times;
  std::size_t steps = 0, atoms = 0;
  bool found = true, exhausted = false;
  TruthValue tv;
  for (int run = 0; run < 21; ++run) {
    AtomSpace s;
    const Handle target = build(s);
    atoms = s.size();
    pln::BackwardChainer chainer(s, pln::ChainerOptions::query());
    const auto start = Clock::now();
    const pln::ProofTree proof = chainer.prove(target);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    steps = chainer.stats().steps;
    exhausted = chainer.stats().budget_exhausted;
    found = found && proof.found;
    if (proof.found) tv = proof.rootNode().tv;
  }
  std::sort(times.begin(), times.end());
  std::printf("%-44s %9zu atoms %10.3f ms (median of 21, max %.3f) %6zu steps  %s %s%s\n", label,
              atoms, times[times.size() / 2], times.back(), steps, found ? "found" : "NOT FOUND",
              tv.toString().c_str(), exhausted ? " (budget exhausted)" : "");
}

Handle conceptNode(AtomSpace& s, int i) {
  return s.addNode(AtomType::kConceptNode, "n" + std::to_string(i));
}

Handle inherits(AtomSpace& s, int a, int b, double strength) {
  const Handle l = s.addLink(AtomType::kInheritanceLink, {conceptNode(s, a), conceptNode(s, b)});
  s.setTruthValue(l, TruthValue(strength, 0.9));
  return l;
}

// n0 -> n1 -> ... -> n_length; the query n0 -> n_length.
Handle deductionChain(AtomSpace& s, int length) {
  for (int i = 0; i < length; ++i) inherits(s, i, i + 1, 0.95);
  return s.addLink(AtomType::kInheritanceLink, {conceptNode(s, 0), conceptNode(s, length)});
}

// A tree of `links` child -> parent inheritances, ten children a node (n0 the
// root, n_i's parent n_((i-1)/10)); the query from the last leaf to the root, or back.
Handle taxonomy(AtomSpace& s, int links, bool upwards) {
  for (int i = 1; i <= links; ++i) inherits(s, i, (i - 1) / 10, 0.9 + 0.1 * ((i * 7) % 10) / 10.0);
  const Handle leaf = conceptNode(s, links), root = conceptNode(s, 0);
  return s.addLink(AtomType::kInheritanceLink,
                   upwards ? std::vector{leaf, root} : std::vector{root, leaf});
}

// 10^4 concepts, each inheriting from ten random later ones: 10^5 links; the
// query from n0 to the last concept.
Handle randomGraph(AtomSpace& s, int concepts) {
  std::uint32_t x = 12345;
  const auto next = [&x] { return x = x * 1664525u + 1013904223u; };
  for (int i = 0; i + 1 < concepts; ++i) {
    for (int k = 0; k < 10; ++k) {
      const int j = i + 1 + static_cast<int>(next() >> 8) % (concepts - i - 1);
      inherits(s, i, j, 0.8 + 0.2 * static_cast<double>(next() >> 8) / (1u << 24));
    }
  }
  return s.addLink(AtomType::kInheritanceLink, {conceptNode(s, 0), conceptNode(s, concepts - 1)});
}

int main() {
  std::printf("bench-reasoning\n");
  std::printf("atoms inserted per second: %.0f (10^5 nodes and links)\n", insertRate(100000));
  planIn("fetch plan, paper's knowledge base", 0, 0);
  planIn("+ 10^4 irrelevant atoms, 10^3 distractors", 10000, 1000);
  planIn("+ 10^5 irrelevant atoms, 10^3 distractors", 100000, 1000);
  decide("decision, learned objects (instance case)", "-1");
  decide("decision, new objects (kind-level case)", "-9");
  // Linear in the chain's length: the time per action stays the same.
  for (int length : {256, 1024, 3072}) chainOf(length);
  query("PLN query: deduction chain of 100 links",
        [](AtomSpace& s) { return deductionChain(s, 100); });
  query("PLN query: 10^5-link taxonomy, leaf to root",
        [](AtomSpace& s) { return taxonomy(s, 100000, true); });
  query("PLN query: 10^5-link taxonomy, root to leaf",
        [](AtomSpace& s) { return taxonomy(s, 100000, false); });
  query("PLN query: 10^5 random links, n0 to n9999",
        [](AtomSpace& s) { return randomGraph(s, 10000); });
  return 0;
}
