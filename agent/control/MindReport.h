#pragma once
// What the agent learned and what it is doing, read from an AgentMind and
// never changing it: the full explanation (learned implications with truth
// values, kind-level knowledge, disappointments, analogies, variations, the
// strongest candidates and why they fall short, the current and last plan and
// the last plan's inference trajectory), and the brief wire::Mind published to
// those who watch.

#include <iosfwd>

#include "agent/control/AgentMind.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

// As text; the trajectory also as DOT when `dot` is given.
void explain(const AgentMind& mind, std::ostream& text, std::ostream* dot = nullptr);
// What it plans, why, what it believes most and attends to: the same
// knowledge as explain(), in brief.
wire::Mind publicMind(const AgentMind& mind);

}  // namespace fetchworld::agent
