// scripted-demo: one process that plays both the teacher and a hand-written
// fetching agent against a running simserver, until the learning agent exists.
#include <iostream>

#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/DataPaths.h"
#include "common/Log.h"
#include "teacher/scripted/ScriptedDemo.h"

namespace po = boost::program_options;
using namespace fetchworld;

int main(int argc, char** argv) {
  po::options_description options("Options");
  addServerOptions(options);
  addTeacherTokenOption(options);
  auto add = options.add_options();
  add("curriculum", po::value<std::string>()->default_value(dataFile("curricula/fetch.json")),
      "the teacher's curriculum (JSON)");
  add("seed", po::value<std::string>(), "seed of the teacher's throws (default: the curriculum's)");
  po::variables_map vm;
  const std::string summary =
      "Connects as teacher and as agent, and plays fetch: the teacher throws and rewards, the\n"
      "scripted agent fetches using polygon vision only. Exits 0 when the curriculum's criterion "
      "is met.";
  if (auto exit = parseCommandLine(argc, argv, "scripted-demo", summary, options, vm)) return *exit;
  const auto port = serverPort(vm, "scripted-demo");
  if (!port) return kExitUsage;
  const auto seed = vm.count("seed") ? seedFlag(vm, "seed", "scripted-demo") : std::uint64_t{0};
  if (!seed) return kExitUsage;
  try {
    teacher::ScriptedDemoOptions o;
    o.host = vm["host"].as<std::string>();
    o.port = *port;
    o.teacher_token = teacherToken(vm);
    o.curriculum = teacher::Curriculum::load(vm["curriculum"].as<std::string>());
    if (vm.count("seed")) o.curriculum.seed = *seed;
    const teacher::ScriptedDemoResult r = teacher::runScriptedDemo(o, std::cout);
    std::cout << "scripted demo: " << r.successes << " of " << r.episodes
              << " episodes succeeded, criterion " << (r.criterion_met ? "met" : "not met") << ", "
              << r.sim_seconds << " simulated s in " << r.wall_seconds << " wall s\n";
    return r.criterion_met ? kExitOk : kExitFailure;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "scripted-demo") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "scripted-demo") << e.what();
    return kExitFailure;
  }
}
