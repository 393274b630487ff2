#include "common/AgentLoop.h"

#include <algorithm>
#include <chrono>

#include "common/CommandLine.h"
#include "common/Log.h"

namespace fetchworld {

AgentLoopResult runAgentLoop(Client& client, const std::atomic<bool>& stop,
                             const AgentLoopHooks& hooks, const std::string& program) {
  using Clock = std::chrono::steady_clock;
  AgentLoopResult result;
  result.exit_code = kExitOk;
  double last_time = 0;
  while (!stop) {
    std::optional<wire::Envelope> env;
    try {
      env = client.receive(std::chrono::milliseconds(500));
    } catch (const ClientError& e) {
      // The world went away under the agent: not a success.
      if (!stop) {
        FW_LOG(kError, program) << "server gone: " << e.what();
        result.exit_code = kExitFailure;
      }
      break;
    }
    if (!env) continue;
    if (env->has_reply()) {
      if (!env->reply().accepted()) {
        hooks.rejected(env->request_id(), last_time, env->reply().code());
      }
      continue;
    }
    if (env->has_error()) {
      FW_LOG(kWarn, program) << "server error: " << env->error().message();
      if (env->error().fatal()) {
        result.exit_code = kExitFailure;
        break;
      }
      continue;
    }
    if (!env->has_percept()) continue;
    const wire::Percept& p = env->percept();
    last_time = p.time();
    const auto start = Clock::now();
    const std::optional<wire::Command> command = hooks.decide(p);
    const double decide_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    result.decide_ms.push_back(decide_ms);
    if (command) {
      hooks.sent(client.send(*command), p.time());
    } else {
      wire::Command wait;
      wait.mutable_wait();
      client.send(wait);
    }
    if (hooks.after) hooks.after(decide_ms);
  }
  return result;
}

nlohmann::json frameStatistics(std::vector<double> ms) {
  if (ms.empty()) return nlohmann::json::object();
  std::sort(ms.begin(), ms.end());
  return {{"frames", ms.size()},
          {"frame_ms_median", ms[ms.size() / 2]},
          {"frame_ms_p99", ms[std::min(ms.size() - 1, ms.size() * 99 / 100)]}};
}

}  // namespace fetchworld
