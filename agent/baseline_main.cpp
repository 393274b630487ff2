// baseline-agent: a baseline learner (tabular Q-learning or random) as a
// client of simserver, with agentd's perception and actions, for comparisons
// on the same server, teacher and curriculum.
#include <signal.h>

#include <atomic>
#include <fstream>
#include <iostream>

#include "agent/baselines/BaselineAgent.h"
#include "common/AgentLoop.h"
#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/DataPaths.h"
#include "common/Log.h"

namespace po = boost::program_options;
using namespace fetchworld;

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) {
  g_stop = true;
}
}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  addServerOptions(options);
  auto add = options.add_options();
  add("learner", po::value<std::string>()->default_value("q"),
      "q (tabular Q-learning, the configuration agent/q-learning.json) or random "
      "(agent/random.json)");
  add("config", po::value<std::string>(),
      "the learner's configuration (JSON), instead of the one --learner names");
  add("seed", po::value<std::string>()->default_value("1"), "seed of the learner's choices");
  add("dump", po::value<std::string>(), "at exit, write what was learned (the Q-table) here");
  po::variables_map vm;
  if (auto exit = parseCommandLine(argc, argv, "baseline-agent",
                                   "A baseline learner for comparisons: tabular Q-learning or "
                                   "random choices over agentd's perception and actions.",
                                   options, vm)) {
    return *exit;
  }
  const auto port = serverPort(vm, "baseline-agent");
  if (!port) return kExitUsage;
  std::string config_path;
  if (vm.count("config")) {
    config_path = vm["config"].as<std::string>();
  } else if (vm["learner"].as<std::string>() == "q") {
    config_path = dataFile("agent/q-learning.json");
  } else if (vm["learner"].as<std::string>() == "random") {
    config_path = dataFile("agent/random.json");
  } else {
    std::cerr << "baseline-agent: --learner must be q or random, not '"
              << vm["learner"].as<std::string>() << "'\n";
    return kExitUsage;
  }
  const auto seed = seedFlag(vm, "seed", "baseline-agent");
  if (!seed) return kExitUsage;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    agent::BaselineAgent agent(agent::BaselineConfig::load(config_path), *seed);
    Client client;
    client.connect(vm["host"].as<std::string>(), *port);
    const wire::Welcome welcome = client.hello(wire::ROLE_AGENT, "baseline-agent");
    FW_LOG(kInfo, "baseline-agent")
        << "controlling '" << welcome.avatar() << "' in world '" << welcome.world().name() << "'";
    AgentLoopHooks hooks;
    hooks.decide = [&](const wire::Percept& p) { return agent.onPercept(p); };
    hooks.sent = [&](std::uint64_t id, double) { agent.sent(id); };
    hooks.rejected = [&](std::uint64_t id, double, wire::RejectCode) { agent.rejected(id); };
    const AgentLoopResult result = runAgentLoop(client, g_stop, hooks, "baseline-agent");
    if (vm.count("dump")) {
      std::ofstream out(vm["dump"].as<std::string>());
      agent.learner().describe(out);
    }
    nlohmann::json stats = frameStatistics(result.decide_ms);
    if (!stats.empty()) {
      stats["decisions"] = agent.decisions();
      stats["table_size"] = agent.learner().tableSize();
      std::cout << stats.dump() << std::endl;
    }
    return result.exit_code;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "baseline-agent") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "baseline-agent") << e.what();
    return kExitFailure;
  }
}
