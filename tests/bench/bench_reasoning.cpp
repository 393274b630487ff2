// bench-reasoning: speed of the AtomSpace and the backward chainer. Prints
// atoms inserted per second, and the time and chainer steps to find the fetch
// plan in the paper's knowledge base alone and padded with irrelevant atoms
// and distractor implications.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "KnowledgeBases.h"
#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/Schematizer.h"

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

}  // namespace

int main() {
  std::printf("bench-reasoning\n");
  std::printf("atoms inserted per second: %.0f (10^5 nodes and links)\n", insertRate(100000));
  planIn("fetch plan, paper's knowledge base", 0, 0);
  planIn("+ 10^4 irrelevant atoms, 10^3 distractors", 10000, 1000);
  planIn("+ 10^5 irrelevant atoms, 10^3 distractors", 100000, 1000);
  // Linear in the chain's length: the time per action stays the same.
  for (int length : {256, 1024, 3072}) chainOf(length);
  return 0;
}
