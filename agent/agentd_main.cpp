// agentd: the learning agent as a client of simserver. Perceives through
// polygon vision, mines, reasons with PLN and acts; saves what it learned.
#include <signal.h>

#include <atomic>
#include <iostream>

#include "agent/control/AgentConfig.h"
#include "agent/control/AgentDaemon.h"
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
  add("config", po::value<std::string>()->default_value(dataFile("agent/agent.json")),
      "the agent's configuration (JSON)");
  add("seed", po::value<std::string>()->default_value("1"), "seed of the exploration");
  add("load", po::value<std::string>(), "resume from this saved AtomSpace (Atomese)");
  add("save", po::value<std::string>(), "save the AtomSpace here periodically and at exit");
  add("save-period", po::value<double>(),
      "wall seconds between saves (default: the configuration's save_period)");
  add("explain", po::value<std::string>(),
      "at exit, write the learned implications, the plan and its inference trajectory here "
      "(and the trajectory as DOT to FILE.dot)");
  add("mind-rate", po::value<double>()->default_value(2),
      "times a wall second, at most, that the agent publishes its plan and beliefs to observers "
      "(wire::Mind; at once when the plan changes); 0 publishes nothing");
  add("print-config", po::bool_switch(),
      "print every value of the configuration in force, with where it comes from, and exit");
  po::variables_map vm;
  if (auto exit = parseCommandLine(argc, argv, "agentd",
                                   "The learning agent: perception, mining, PLN, schema execution.",
                                   options, vm)) {
    return *exit;
  }
  agent::AgentDaemonOptions o;
  o.config = vm["config"].as<std::string>();
  if (vm["print-config"].as<bool>()) {
    try {
      agent::AgentConfig::load(o.config).print(std::cout);
      return kExitOk;
    } catch (const ConfigError& e) {
      FW_LOG(kError, "agentd") << e.what();
      return kExitUsage;
    }
  }
  o.mind_rate = vm["mind-rate"].as<double>();
  if (!(o.mind_rate >= 0 && o.mind_rate <= 1000)) {
    FW_LOG(kError, "agentd") << "--mind-rate must be from 0 to 1000, not " << o.mind_rate;
    return kExitUsage;
  }
  const auto port = serverPort(vm, "agentd");
  if (!port) return kExitUsage;
  o.host = vm["host"].as<std::string>();
  o.port = *port;
  const auto seed = seedFlag(vm, "seed", "agentd");
  if (!seed) return kExitUsage;
  o.seed = *seed;
  if (vm.count("load")) o.load = vm["load"].as<std::string>();
  if (vm.count("save")) o.save = vm["save"].as<std::string>();
  if (vm.count("save-period")) o.save_period = vm["save-period"].as<double>();
  if (vm.count("explain")) o.explain = vm["explain"].as<std::string>();
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  return agent::runAgentDaemon(o, g_stop);
}
