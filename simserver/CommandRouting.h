#pragma once
// A client's Command to the World: which of the World's actions it is, for
// which avatar, checked against what the client's role may do.

#include <cstdint>
#include <functional>
#include <string>

#include "fetchworld.pb.h"
#include "simserver/world/World.h"

namespace fetchworld::sim {

// What a client means by an id: a name for a teacher, an opaque id for an agent.
struct Target {
  int object = -1;
  int avatar = -1;
};

struct CommandSender {
  int avatar = -1;  // none: an observer, which may only wait
  bool teacher = false;
  std::function<Target(const std::string& id)> resolve;
};

CommandResult applyCommand(World& world, const CommandSender& sender, const wire::Command& command,
                           std::uint64_t request_id);

}  // namespace fetchworld::sim
