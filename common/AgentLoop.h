#pragma once
// The loop every agent process runs over its Client: each percept gets one
// decision, a command or, when there is none, Wait (so that a lockstep world
// moves on); refusals and the server's errors are passed on or logged; the
// time each decision took is measured. agentd and baseline-agent differ only
// in their hooks.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/Client.h"
#include "fetchworld.pb.h"

namespace fetchworld {

struct AgentLoopHooks {
  // The decision for a percept: a command to send, or nothing.
  std::function<std::optional<wire::Command>(const wire::Percept&)> decide;
  // The decision went out under this request id.
  std::function<void(std::uint64_t request_id, double time)> sent;
  // The server refused the command of this request id.
  std::function<void(std::uint64_t request_id, double time, wire::RejectCode code)> rejected;
  // After each percept's command, with the time the decision took: publishing,
  // saving. May be empty.
  std::function<void(double decide_ms)> after;
};

struct AgentLoopResult {
  int exit_code = 0;              // kExitOk, or kExitFailure when the world went away or erred
  std::vector<double> decide_ms;  // per percept
};

// Runs until `stop` or the connection ends; `program` names the log lines.
AgentLoopResult runAgentLoop(Client& client, const std::atomic<bool>& stop,
                             const AgentLoopHooks& hooks, const std::string& program);

// {"frames", "frame_ms_median", "frame_ms_p99"} of a run; empty when it saw no frame.
nlohmann::json frameStatistics(std::vector<double> decide_ms);

}  // namespace fetchworld
