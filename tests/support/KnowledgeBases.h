#pragma once
// Knowledge-base padding for the reasoning tests and benchmarks: irrelevant
// atoms, and distractor implications over other actions and objects that are
// weaker or less confident than the fetch knowledge.

#include <cstdint>
#include <random>
#include <string>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::test {

inline agent::Handle doneAction(agent::AtomSpace& s, const std::string& action,
                                const std::string& object) {
  using agent::AtomType;
  std::vector<agent::Handle> exec = {s.addNode(AtomType::kGroundedSchemaNode, action)};
  if (!object.empty()) exec.push_back(s.addNode(AtomType::kConceptNode, object));
  return s.addLink(AtomType::kEvaluationLink,
                   {s.addNode(AtomType::kPredicateNode, "done"),
                    s.addLink(AtomType::kExecutionLink, std::move(exec))});
}

inline agent::Handle evaluation(agent::AtomSpace& s, const std::string& predicate,
                                const std::string& object) {
  using agent::AtomType;
  std::vector<agent::Handle> out = {s.addNode(AtomType::kPredicateNode, predicate)};
  if (!object.empty()) out.push_back(s.addNode(AtomType::kConceptNode, object));
  return s.addLink(AtomType::kEvaluationLink, std::move(out));
}

// `count` atoms no inference needs: perceptual facts about unrelated things.
inline void addIrrelevantAtoms(agent::AtomSpace& s, int count, std::uint64_t seed) {
  using agent::AtomType;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  int added = 0;
  for (int i = 0; added < count; ++i) {
    const auto thing = s.addNode(AtomType::kConceptNode, "thing" + std::to_string(i));
    const auto colour = s.addNode(AtomType::kPredicateNode, "colour" + std::to_string(i % 17));
    const auto link = s.addLink(AtomType::kEvaluationLink, {colour, thing});
    s.setTruthValue(link, {unit(rng), unit(rng) * 0.5});
    added += 2;
  }
}

// `count` implications that lead to holding or Reward through other objects
// and actions, each at a lower strength or a lower confidence than the fetch
// knowledge (strength <= 0.6 at confidence <= 0.0099, or strength up to 0.95
// at confidence <= 0.002), plus a cycle.
inline void addDistractors(agent::AtomSpace& s, int count, std::uint64_t seed) {
  using agent::AtomType;
  std::mt19937_64 rng(seed);
  const char* objects[] = {"Block", "Crate", "Can", "Teacher", "Ball", "Wall"};
  const char* actions[] = {"goto", "lift", "drop", "bark", "sit", "jump", "turn", "step"};
  std::uniform_int_distribution<int> object(0, 5), action(0, 7), length(1, 3);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto reward =
      s.addLink(AtomType::kEvaluationLink, {s.addNode(AtomType::kPredicateNode, "Reward")});
  for (int i = 0; i < count; ++i) {
    std::vector<agent::Handle> steps;
    const int n = length(rng);
    for (int k = 0; k < n; ++k) {
      const char* a = actions[action(rng)];
      steps.push_back(unit(rng) < 0.3 ? evaluation(s, "holding", objects[object(rng)])
                                      : doneAction(s, a, objects[object(rng)]));
    }
    const auto antecedent =
        steps.size() == 1 ? steps[0] : s.addLink(AtomType::kSequentialAndLink, steps);
    const auto consequent =
        unit(rng) < 0.5 ? reward : evaluation(s, "holding", objects[object(rng)]);
    const auto link = s.addLink(AtomType::kPredictiveImplicationLink, {antecedent, consequent});
    if (!s.truthValue(link).isUnknown()) continue;  // a fetch implication: keep its value
    const bool strong = unit(rng) < 0.3;
    s.setTruthValue(link, strong ? agent::TruthValue(0.8 + 0.15 * unit(rng), 0.002 * unit(rng))
                                 : agent::TruthValue(0.6 * unit(rng), 0.0099 * unit(rng)));
  }
  // Cycles: Reward and holding imply each other.
  const auto holding = evaluation(s, "holding", "Ball");
  s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {reward, holding}), {0.5, 0.01});
}

// A chain of `length` actions over the action semantics already in `s`: s0
// holds; PredImp(SeqAnd(s(i-1), try step xi), si) for each i, and
// PredImp(s(length), Reward). Returns the Reward goal.
inline agent::Handle addActionChain(agent::AtomSpace& s, int length) {
  using agent::AtomType;
  const auto state = s.addNode(AtomType::kPredicateNode, "state");
  const auto tries = s.addNode(AtomType::kPredicateNode, "try");
  const auto step = s.addNode(AtomType::kGroundedSchemaNode, "step");
  auto stateNumber = [&](int i) {
    return s.addLink(AtomType::kEvaluationLink,
                     {state, s.addNode(AtomType::kConceptNode, "s" + std::to_string(i))});
  };
  s.setTruthValue(stateNumber(0), {1.0, 0.9});
  for (int i = 1; i <= length; ++i) {
    const auto act = s.addLink(
        AtomType::kEvaluationLink,
        {tries, s.addLink(AtomType::kExecutionLink,
                          {step, s.addNode(AtomType::kConceptNode, "x" + std::to_string(i))})});
    const auto seq = s.addLink(AtomType::kSequentialAndLink, {stateNumber(i - 1), act});
    s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {seq, stateNumber(i)}),
                    {0.999, 0.9});
  }
  const auto reward =
      s.addLink(AtomType::kEvaluationLink, {s.addNode(AtomType::kPredicateNode, "Reward")});
  s.setTruthValue(s.addLink(AtomType::kPredictiveImplicationLink, {stateNumber(length), reward}),
                  {0.999, 0.9});
  return reward;
}

}  // namespace fetchworld::test
