// scripted-demo: one process that plays both the teacher and a hand-written
// fetching agent against a running simserver, until the learning agent exists.
#include <iostream>

#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/Log.h"
#include "teacher/ScriptedDemo.h"

namespace po = boost::program_options;
using namespace fetchworld;

int main(int argc, char** argv) {
  po::options_description options("Options");
  options.add_options()("host", po::value<std::string>()->default_value("127.0.0.1"),
                        "simserver host")("port", po::value<unsigned>(),
                                          "simserver port (required)")(
      "episodes", po::value<int>()->default_value(3), "episodes to play")(
      "seed", po::value<std::uint64_t>()->default_value(1), "seed of the teacher's throws");
  po::variables_map vm;
  const std::string summary =
      "Connects as teacher and as agent, and plays fetch: the teacher throws and rewards, the\n"
      "scripted agent fetches using polygon vision only. Exits 0 when every episode succeeds.";
  if (auto exit = parseCommandLine(argc, argv, "scripted-demo", summary, options, vm)) return *exit;
  if (!vm.count("port") || vm["port"].as<unsigned>() > 65535) {
    std::cerr << "scripted-demo: --port is required (1-65535)\n";
    return kExitUsage;
  }
  try {
    teacher::ScriptedDemoOptions o;
    o.host = vm["host"].as<std::string>();
    o.port = static_cast<std::uint16_t>(vm["port"].as<unsigned>());
    o.teacher.episodes = vm["episodes"].as<int>();
    o.teacher.seed = vm["seed"].as<std::uint64_t>();
    const teacher::ScriptedDemoResult r = teacher::runScriptedDemo(o, std::cout);
    std::cout << "scripted demo: " << r.successes << " of " << r.episodes << " episodes returned, "
              << r.sim_seconds << " simulated s in " << r.wall_seconds << " wall s\n";
    return r.successes == r.episodes ? kExitOk : kExitFailure;
  } catch (const std::exception& e) {
    FW_LOG(kError, "scripted-demo") << e.what();
    return kExitFailure;
  }
}
