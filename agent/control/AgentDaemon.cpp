#include "agent/control/AgentDaemon.h"

#include <chrono>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "agent/atoms/Atomese.h"
#include "agent/control/AgentConfig.h"
#include "agent/control/AgentMind.h"
#include "agent/control/MindPublisher.h"
#include "agent/control/MindReport.h"
#include "common/AgentLoop.h"
#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/Log.h"

namespace fetchworld::agent {
namespace {

using Clock = std::chrono::steady_clock;

void writeExplanation(const AgentMind& mind, const std::string& path) {
  std::ofstream text(path);
  std::ofstream dot(path + ".dot");
  explain(mind, text, &dot);
}

int run(AgentMind& mind, const AgentDaemonOptions& o, double save_period,
        const std::atomic<bool>& stop) {
  Client client;
  client.connect(o.host, o.port);
  const wire::Welcome welcome = client.hello(wire::ROLE_AGENT, "agentd");
  FW_LOG(kInfo, "agentd") << "controlling '" << welcome.avatar() << "' in world '"
                          << welcome.world().name() << "'";
  MindPublisher publisher(o.mind_rate);
  auto last_save = Clock::now();
  std::optional<Intent> intent;  // the decision of the latest percept
  AgentLoopHooks hooks;
  hooks.decide = [&](const wire::Percept& p) -> std::optional<wire::Command> {
    intent = mind.onPercept(p);
    if (!intent) return std::nullopt;
    return intent->command;
  };
  hooks.sent = [&](std::uint64_t id, double time) { mind.sent(id, *intent, time); };
  hooks.rejected = [&](std::uint64_t id, double time, wire::RejectCode code) {
    mind.rejected(id, time, code);
  };
  hooks.after = [&](double decide_ms) {
    // After the command: publishing never delays a decision.
    publisher.frameTook(decide_ms);
    publisher.maybePublish(mind, client);
    if (!o.save.empty() && Clock::now() - last_save > std::chrono::duration<double>(save_period)) {
      mind.save(o.save);
      last_save = Clock::now();
    }
  };
  const AgentLoopResult result = runAgentLoop(client, stop, hooks, "agentd");
  if (!o.save.empty()) mind.save(o.save);
  if (!o.explain.empty()) writeExplanation(mind, o.explain);
  nlohmann::json stats = frameStatistics(result.decide_ms);
  if (!stats.empty()) {
    stats["atoms"] = mind.space().size();
    std::cout << stats.dump() << std::endl;
  }
  return result.exit_code;
}

}  // namespace

int runAgentDaemon(const AgentDaemonOptions& o, const std::atomic<bool>& stop) {
  try {
    AgentConfig config = AgentConfig::load(o.config);
    const double save_period = o.save_period.value_or(config.save_period);
    AgentMind mind(std::move(config), o.seed);
    if (!o.load.empty()) {
      try {
        mind.load(o.load);
      } catch (const std::runtime_error& e) {
        FW_LOG(kError, "agentd") << "--load: " << e.what();
        return kExitUsage;  // a bad input file, as docs/executables.md promises
      }
    }
    return run(mind, o, save_period, stop);
  } catch (const ConfigError& e) {
    FW_LOG(kError, "agentd") << e.what();
    return kExitUsage;
  } catch (const AtomeseError& e) {
    // The axioms, the goal or what to avoid, as the configuration names them: bad input.
    FW_LOG(kError, "agentd") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "agentd") << e.what();
    return kExitFailure;
  }
}

}  // namespace fetchworld::agent
