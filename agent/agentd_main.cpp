// agentd: the learning agent as a client of simserver. Perceives through
// polygon vision, mines, reasons with PLN and acts; saves what it learned.
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/atoms/Atomese.h"
#include "agent/control/AgentMind.h"
#include "agent/control/MindReport.h"
#include "common/AgentLoop.h"
#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/DataPaths.h"
#include "common/Log.h"
#include "common/Version.h"

namespace po = boost::program_options;
using namespace fetchworld;
using Clock = std::chrono::steady_clock;

namespace {
std::atomic<bool> g_stop{false};
void onSignal(int) {
  g_stop = true;
}

// Publishes the agent's Mind at most `rate` times a wall second, and when the
// plan changes, with a tenth of a second between publications at least; with
// the median and 99th percentile of its last 1,000 frames' decision times.
class MindPublisher {
 public:
  explicit MindPublisher(double rate) : rate_(rate) {}
  void frameTook(double ms) {
    if (recent_ms_.size() < kWindow) {
      recent_ms_.push_back(ms);
    } else {
      recent_ms_[next_++ % kWindow] = ms;
    }
  }
  void maybePublish(const agent::AgentMind& mind, Client& client) {
    if (rate_ <= 0) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    // The plan by its steps' ExecutionLinks (no text built every frame), and what remains.
    std::vector<agent::Handle> plan;
    if (mind.following()) {
      for (const auto& step : mind.lastPlan().steps) plan.push_back(step.execution);
    }
    const std::size_t remaining = mind.plan().steps.size();
    const bool changed = plan != last_plan_ || remaining != last_remaining_;
    if (since < 1.0 / rate_ && !(changed && since >= 0.1)) return;
    wire::Envelope envelope;
    envelope.set_protocol_major(kProtocolMajor);
    *envelope.mutable_mind() = agent::publicMind(mind);
    if (!recent_ms_.empty()) {
      std::vector<double> sorted = recent_ms_;
      std::sort(sorted.begin(), sorted.end());
      auto& counters = *envelope.mutable_mind()->mutable_counters();
      counters["frame_ms_median"] = sorted[sorted.size() / 2];
      counters["frame_ms_p99"] = sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
    }
    client.sendEnvelope(envelope);
    last_ = now;
    last_plan_ = plan;
    last_remaining_ = remaining;
  }

 private:
  double rate_;
  Clock::time_point last_{};
  std::vector<agent::Handle> last_plan_;  // the steps' ExecutionLinks
  std::size_t last_remaining_ = 0;
  static constexpr std::size_t kWindow = 1000;
  std::vector<double> recent_ms_;
  std::size_t next_ = 0;
};

void writeExplanation(const agent::AgentMind& mind, const std::string& path) {
  std::ofstream text(path);
  std::ofstream dot(path + ".dot");
  agent::explain(mind, text, &dot);
}
}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  addServerOptions(options);
  auto add = options.add_options();
  add("config", po::value<std::string>()->default_value(dataFile("agent/agent.json")),
      "the agent's configuration (JSON)");
  add("seed", po::value<std::uint64_t>()->default_value(1), "seed of the exploration");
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
  if (vm["print-config"].as<bool>()) {
    try {
      agent::AgentConfig::load(vm["config"].as<std::string>()).print(std::cout);
      return kExitOk;
    } catch (const ConfigError& e) {
      FW_LOG(kError, "agentd") << e.what();
      return kExitUsage;
    }
  }
  const double mind_rate = vm["mind-rate"].as<double>();
  if (!(mind_rate >= 0 && mind_rate <= 1000)) {
    FW_LOG(kError, "agentd") << "--mind-rate must be from 0 to 1000, not " << mind_rate;
    return kExitUsage;
  }
  const auto port = serverPort(vm, "agentd");
  if (!port) return kExitUsage;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const std::string save = vm.count("save") ? vm["save"].as<std::string>() : "";
  try {
    agent::AgentConfig config = agent::AgentConfig::load(vm["config"].as<std::string>());
    const double save_period =
        vm.count("save-period") ? vm["save-period"].as<double>() : config.save_period;
    agent::AgentMind mind(std::move(config), vm["seed"].as<std::uint64_t>());
    if (vm.count("load")) {
      try {
        mind.load(vm["load"].as<std::string>());
      } catch (const std::runtime_error& e) {
        FW_LOG(kError, "agentd") << "--load: " << e.what();
        return kExitUsage;  // a bad input file, as docs/executables.md promises
      }
    }
    Client client;
    client.connect(vm["host"].as<std::string>(), *port);
    const wire::Welcome welcome = client.hello(wire::ROLE_AGENT, "agentd");
    FW_LOG(kInfo, "agentd") << "controlling '" << welcome.avatar() << "' in world '"
                            << welcome.world().name() << "'";
    MindPublisher publisher(mind_rate);
    auto last_save = Clock::now();
    std::optional<agent::Intent> intent;  // the decision of the latest percept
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
      if (!save.empty() && Clock::now() - last_save > std::chrono::duration<double>(save_period)) {
        mind.save(save);
        last_save = Clock::now();
      }
    };
    const AgentLoopResult result = runAgentLoop(client, g_stop, hooks, "agentd");
    if (!save.empty()) mind.save(save);
    if (vm.count("explain")) writeExplanation(mind, vm["explain"].as<std::string>());
    nlohmann::json stats = frameStatistics(result.decide_ms);
    if (!stats.empty()) {
      stats["atoms"] = mind.space().size();
      std::cout << stats.dump() << std::endl;
    }
    return result.exit_code;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "agentd") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "agentd") << e.what();
    return kExitFailure;
  }
}
