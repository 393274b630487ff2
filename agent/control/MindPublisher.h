#pragma once
// Publishes the agent's Mind (MindReport's publicMind) to the server at most
// `rate` times a wall second, and when the plan changes, with a tenth of a
// second between publications at least; with the median and 99th percentile
// of its last 1,000 frames' decision times.

#include <chrono>
#include <cstddef>
#include <vector>

#include "agent/control/AgentMind.h"
#include "common/Client.h"

namespace fetchworld::agent {

class MindPublisher {
 public:
  explicit MindPublisher(double rate) : rate_(rate) {}
  void frameTook(double ms);
  void maybePublish(const AgentMind& mind, Client& client);

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kWindow = 1000;
  double rate_;
  Clock::time_point last_{};
  std::vector<Handle> last_plan_;  // the steps' ExecutionLinks
  std::size_t last_remaining_ = 0;
  std::vector<double> recent_ms_;
  std::size_t next_ = 0;
};

}  // namespace fetchworld::agent
