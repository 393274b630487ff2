#include "agent/pln/Schematizer.h"

#include <functional>

namespace fetchworld::agent::pln {

std::vector<Handle> triedActions(const AtomSpace& space, const ProofTree& proof,
                                 const std::string& action_predicate) {
  if (!proof.found) return {};
  return triedActions(space, proof.nodes, proof.root,
                      space.findNode(AtomType::kPredicateNode, action_predicate));
}

std::vector<Handle> triedActions(const AtomSpace& space, const std::vector<ProofNode>& nodes,
                                 std::size_t from, Handle predicate) {
  std::vector<Handle> actions;
  std::function<void(std::size_t)> walk = [&](std::size_t i) {
    const ProofNode& n = nodes[i];
    const Handle a = n.atom;
    if (predicate && space.type(a) == AtomType::kEvaluationLink && space.outgoing(a).size() == 2 &&
        space.outgoing(a, 0) == predicate && !space.hasVariables(a)) {
      actions.push_back(space.outgoing(a, 1));
      return;
    }
    for (std::size_t p : n.premises) walk(p);
  };
  walk(from);
  return actions;
}

std::vector<Handle> removeRepetition(std::vector<Handle> actions) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t length = 1; length * 2 <= actions.size() && !changed; ++length) {
      for (std::size_t i = 0; i + 2 * length <= actions.size(); ++i) {
        if (std::equal(actions.begin() + i, actions.begin() + i + length,
                       actions.begin() + i + length)) {
          actions.erase(actions.begin() + i + length, actions.begin() + i + 2 * length);
          changed = true;
          break;
        }
      }
    }
  }
  return actions;
}

Schema schematize(const AtomSpace& space, const ProofTree& proof,
                  const std::string& action_predicate) {
  Schema schema;
  for (Handle x : removeRepetition(triedActions(space, proof, action_predicate))) {
    SchemaStep step;
    step.execution = x;
    if (space.type(x) == AtomType::kExecutionLink && !space.outgoing(x).empty()) {
      const auto& out = space.outgoing(x);
      step.action = space.isNode(out[0]) ? space.name(out[0]) : "?";
      for (std::size_t i = 1; i < out.size(); ++i) {
        if (space.type(out[i]) == AtomType::kListLink) {
          for (Handle arg : space.outgoing(out[i])) {
            step.arguments.push_back(space.isNode(arg) ? space.name(arg) : "?");
          }
        } else {
          step.arguments.push_back(space.isNode(out[i]) ? space.name(out[i]) : "?");
        }
      }
    } else if (space.isNode(x)) {
      step.action = space.name(x);
    }
    schema.steps.push_back(std::move(step));
  }
  return schema;
}

std::string SchemaStep::toString() const {
  std::string out = "try " + action;
  for (const auto& a : arguments) out += " " + a;
  return out;
}

std::string Schema::toString() const {
  std::string out;
  for (const SchemaStep& s : steps) out += s.toString() + "\n";
  return out;
}

}  // namespace fetchworld::agent::pln
