#pragma once
// Predicate schematization: a proof tree becomes a schema, the ordered list of
// actions it relies on being tried. The order of modus ponens' and
// SequentialAnd's premises is the temporal order (section 5.1 of the paper),
// so an in-order walk of the proof gives the plan.

#include <string>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/pln/ProofTree.h"

namespace fetchworld::agent::pln {

struct SchemaStep {
  Handle execution;    // (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Ball"))
  std::string action;  // "goto"
  std::vector<std::string> arguments;  // {"Ball"}
  // "try goto Ball", as the paper writes a step.
  std::string toString() const;
};

struct Schema {
  std::vector<SchemaStep> steps;
  // "try goto Ball\ntry lift Ball\n...", as the paper writes schemata.
  std::string toString() const;
};

// The atoms X of the proof's leaves (action_predicate X), in temporal order;
// a sub-proof used twice contributes its actions twice.
std::vector<Handle> triedActions(const AtomSpace& space, const ProofTree& proof,
                                 const std::string& action_predicate);
// The same for the proof below node `from` of `nodes`.
std::vector<Handle> triedActions(const AtomSpace& space, const std::vector<ProofNode>& nodes,
                                 std::size_t from, Handle action_predicate);

// Removes immediately repeated runs of steps (goto B, lift B, goto B, lift B
// becomes goto B, lift B): the paper's "simple reduction process".
std::vector<Handle> removeRepetition(std::vector<Handle> actions);

// triedActions, reduced, as steps.
Schema schematize(const AtomSpace& space, const ProofTree& proof,
                  const std::string& action_predicate = "try");

}  // namespace fetchworld::agent::pln
