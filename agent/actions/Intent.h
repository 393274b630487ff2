#pragma once
// A command to send and the action it is, (ExecutionLink (GroundedSchemaNode
// a) X): what every part of the mind that acts returns.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/actions/ActionVocabulary.h"
#include "agent/atoms/AtomSpace.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/PerceptualPredicates.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

struct Intent {
  wire::Command command;
  Handle execution;
  bool continues = false;  // re-aims the running action rather than starting another
};

// (ExecutionLink (GroundedSchemaNode action) (ConceptNode argument)...), added if new.
Handle executionLink(AtomSpace& space, PredicateEvaluator& predicates, const std::string& action,
                     const std::vector<std::string>& arguments);
// The ExecutionLink of this action on these arguments if it is in the space; none otherwise.
Handle findExecution(const AtomSpace& space, const std::string& action,
                     const std::vector<std::string>& arguments);

// `action` on `object` (none for an action that takes nothing), aimed at its
// position; nothing when the action needs an object and there is none.
std::optional<Intent> intentFor(const ActionDefinition& action, const PerceivedObject* object,
                                AtomSpace& space, PredicateEvaluator& predicates,
                                std::mt19937_64& rng);

}  // namespace fetchworld::agent
