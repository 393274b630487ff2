#pragma once
// What catches the agent's attention in a percept: an object seen moving
// (not the one in hand), and the object nearest to where a sound came from.
// Exploration aims at these first.

#include <string>
#include <utility>
#include <vector>

#include "agent/perception/ObjectRecognizer.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

class Attention {
 public:
  // After `objects` took in `percept`.
  void update(const wire::Percept& percept, const ObjectRecognizer& objects);
  // Each salient object with when it last caught attention, latest last.
  const std::vector<std::pair<std::string, double>>& salient() const { return salient_; }

 private:
  void noticed(const std::string& name, double now);
  std::vector<std::pair<std::string, double>> salient_;
};

}  // namespace fetchworld::agent
