#pragma once
// The server command that carries out one of the agent's actions (an
// ActionDefinition of agent.json) at a point: a goto or a lift at the
// object's position; a turn or a step, being exploratory, by a random amount.
// Shared by agentd's mind and the baseline learners.

#include <optional>
#include <random>

#include <Eigen/Core>

#include "agent/actions/ActionVocabulary.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

// Nothing for a command that takes more than a point or a number.
std::optional<wire::Command> actionCommand(const ActionDefinition& action,
                                           const Eigen::Vector3d& point, std::mt19937_64& rng);

}  // namespace fetchworld::agent
