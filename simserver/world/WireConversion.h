#pragma once
// The edge between the World's plain types and the wire format: what the
// Simulation sends of them.

#include "fetchworld.pb.h"
#include "simserver/world/WorldReports.h"

namespace fetchworld::sim {

wire::RejectCode toWire(Reject code);
wire::ActionStatus toWire(const ActionStatus& status);
wire::Utterance toWire(const Utterance& utterance);
wire::RewardNotice toWire(const RewardNotice& reward);
wire::Touch toWire(const Touch& touch);
wire::WorldEvent toWire(const WorldEvent& event);
// What an agent, which sees no world events, is told of `event` in `percept`:
// an episode reset, with its reasons (World::resetEpisode's text).
void tellAgent(const wire::WorldEvent& event, wire::Percept& percept);

}  // namespace fetchworld::sim
