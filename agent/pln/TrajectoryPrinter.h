#pragma once
// Inference trajectories in readable text, in the spirit of section 6.3 of
// the paper, and as Graphviz DOT.

#include <iosfwd>
#include <string>

#include "agent/atoms/AtomSpace.h"
#include "agent/pln/ProofTree.h"

namespace fetchworld::agent::pln {

// The paper's shorthand: "done goto Ball", "holding Ball", "near(me, teacher)",
// "SeqAnd(holding Ball, done goto Teacher)", "PredImp(A, B)".
std::string shorthand(const AtomSpace& space, Handle h);

// Each conclusion with its truth value and rule, its premises indented below:
//   Reward <0.80, 0.0099> by ModusPonensRule from
//     PredImp(SeqAnd(...), Reward) <0.80, 0.01> (axiom)
//     ...
// A sub-proof used twice is written in full once and referred to after.
void writeTrajectory(const AtomSpace& space, const ProofTree& proof, std::ostream& out);
std::string trajectoryText(const AtomSpace& space, const ProofTree& proof);

// digraph: a node per proof step (shorthand, truth value, rule), an edge from
// each premise to its conclusion.
void writeTrajectoryDot(const AtomSpace& space, const ProofTree& proof, std::ostream& out);

}  // namespace fetchworld::agent::pln
