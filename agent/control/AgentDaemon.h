#pragma once
// agentd's run: the mind as a client of simserver in the agent role, through
// the shared agent loop; publishing its Mind, saving what it learned every
// save period and at the end, and explaining it at exit.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

namespace fetchworld::agent {

struct AgentDaemonOptions {
  std::string host;
  std::uint16_t port = 0;
  std::string config;  // agent.json
  std::uint64_t seed = 1;
  std::string load;                   // a saved AtomSpace to resume from; empty: none
  std::string save;                   // where to save; empty: nowhere
  std::optional<double> save_period;  // wall seconds; none: the configuration's
  std::string explain;                // where to write the explanation at exit; empty: nowhere
  double mind_rate = 2;               // Minds published a wall second, at most
};

// The exit code: kExitOk, kExitUsage for a bad input file, kExitFailure when
// the world went away or erred. Runs until `stop` or the connection ends.
int runAgentDaemon(const AgentDaemonOptions& options, const std::atomic<bool>& stop);

}  // namespace fetchworld::agent
