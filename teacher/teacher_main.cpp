// teacher-bot: the teacher of the fetch experiment as a client of simserver.
// Runs a curriculum (reward stages, throws, criterion) and logs each episode,
// or, with --interactive, lets a person be the teacher from the terminal.
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/Client.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/DataPaths.h"
#include "common/Log.h"
#include "common/Version.h"
#include "teacher/TeacherBot.h"

namespace po = boost::program_options;
using namespace fetchworld;
using Clock = std::chrono::steady_clock;

namespace {

wire::Percept nextPercept(Client& client) {
  while (true) {
    auto env = client.receive(std::chrono::milliseconds(30000));
    if (!env) throw ClientError("no percept from the server for 30 s");
    if (env->has_percept()) return env->percept();
    if (env->has_error() && env->error().fatal()) throw ServerError(env->error());
  }
}

// One line typed by the person: throw [OBJECT] [SPEED] | say WORDS | reward [VALUE] | reset | quit.
bool interactiveCommand(const std::string& line, const std::string& object,
                        const std::string& agent, Client& client, const wire::Percept& p) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  wire::Command c;
  if (verb == "throw") {
    double speed = 3.5;
    std::string what = object, word;
    if (in >> word) {
      try {
        speed = std::stod(word);
      } catch (const std::exception&) {
        what = word;
        in >> speed;
      }
    }
    c.mutable_throw_()->set_object(what);
    c.mutable_throw_()->mutable_direction()->set_x(std::cos(p.self().yaw()));
    c.mutable_throw_()->mutable_direction()->set_y(std::sin(p.self().yaw()));
    c.mutable_throw_()->mutable_direction()->set_z(0.5);
    c.mutable_throw_()->set_speed(speed);
  } else if (verb == "say") {
    std::string rest;
    std::getline(in >> std::ws, rest);
    c.mutable_say()->set_text(rest);
  } else if (verb == "reward") {
    double value = 1.0;
    in >> value;
    c.mutable_reward()->set_agent(agent);
    c.mutable_reward()->set_value(value);
  } else if (verb == "reset") {
    c.mutable_reset_episode();
  } else if (verb == "quit") {
    return false;
  } else if (!verb.empty()) {
    std::cerr << "commands: throw [object] [speed] | say WORDS | reward [value] | reset | quit\n";
    return true;
  } else {
    return true;
  }
  c.set_more(true);
  const auto reply = client.awaitReply(client.send(c));
  std::cerr << (reply.accepted() ? "ok" : "refused: " + reply.reason()) << "\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  addServerOptions(options);
  addTeacherTokenOption(options);
  auto add = options.add_options();
  add("curriculum", po::value<std::string>()->default_value(dataFile("curricula/fetch.json")),
      "the curriculum (JSON): stages, throws, timeout, criterion");
  add("seed", po::value<std::string>(), "seed of the throws (default: the curriculum's)");
  add("last-stage-episodes", po::value<int>(),
      "the last stage runs at most this many episodes, not the curriculum's number (for "
      "learners slower than its schedule)");
  add("start-stage", po::value<int>(),
      "begin at this stage (1 = the first), leaving out those before it (for a learner that "
      "comes with knowledge)");
  add("log", po::value<std::string>(), "write a line of JSON per episode to this file");
  add("summary", po::value<std::string>(), "write the summary JSON to this file (also on stdout)");
  add("interactive", "be the teacher yourself: type throw, say, reward, reset, quit");
  po::variables_map vm;
  if (auto exit =
          parseCommandLine(argc, argv, "teacher-bot",
                           "Teaches an agent to play fetch through simserver.", options, vm)) {
    return *exit;
  }
  const auto port = serverPort(vm, "teacher-bot");
  if (!port) return kExitUsage;
  const auto seed = vm.count("seed") ? seedFlag(vm, "seed", "teacher-bot") : std::uint64_t{0};
  if (!seed) return kExitUsage;
  try {
    teacher::Curriculum curriculum = teacher::Curriculum::load(vm["curriculum"].as<std::string>());
    if (vm.count("seed")) curriculum.seed = *seed;
    if (vm.count("last-stage-episodes")) {
      const int n = vm["last-stage-episodes"].as<int>();
      if (n < 1 || n > 1000000) {
        FW_LOG(kError, "teacher-bot")
            << "--last-stage-episodes must be from 1 to 1000000, not " << n;
        return kExitUsage;
      }
      curriculum.stages.back().episodes = n;
    }
    if (vm.count("start-stage")) {
      const int first = vm["start-stage"].as<int>();
      const int stages = static_cast<int>(curriculum.stages.size());
      if (first < 1 || first > stages) {
        FW_LOG(kError, "teacher-bot") << "--start-stage must be from 1 to " << stages << " (the "
                                      << curriculum.source << "'s stages), not " << first;
        return kExitUsage;
      }
      curriculum.stages.erase(curriculum.stages.begin(), curriculum.stages.begin() + first - 1);
    }
    // Every input file is read before connecting: a bad one is bad usage.
    wire::HelloOptions hello;
    hello.set_token(teacherToken(vm));
    Client client;
    client.connect(vm["host"].as<std::string>(), *port);
    const wire::Welcome welcome = client.hello(wire::ROLE_TEACHER, "teacher-bot", hello);
    std::string agent;
    for (const auto& a : welcome.world().avatars()) {
      if (a.role() == wire::ROLE_AGENT && agent.empty()) agent = a.name();
    }
    if (vm.count("interactive")) {
      // What "throw" alone throws: the first stage's first thrown object.
      const auto& objects = curriculum.stages.front().setup.throw_objects;
      const std::string thrown = objects.empty() ? "" : objects.front();
      std::cerr << "you are the teacher '" << welcome.avatar() << "' of '" << agent
                << "': throw [object] [speed] | say WORDS | reward [value] | reset | quit\n";
      std::string line;
      while (true) {
        const wire::Percept p = nextPercept(client);
        pollfd in{STDIN_FILENO, POLLIN, 0};
        if (::poll(&in, 1, 0) > 0) {
          if (!std::getline(std::cin, line)) break;
          if (!interactiveCommand(line, thrown, agent, client, p)) break;
        }
        wire::Command wait;
        wait.mutable_wait();
        client.send(wait);
      }
      return kExitOk;
    }
    std::ofstream log;
    if (vm.count("log")) log.open(vm["log"].as<std::string>(), std::ios::trunc);
    teacher::TeacherBot bot(curriculum, welcome.avatar(), agent);
    const auto start = Clock::now();
    double sim = 0;
    const bool tty = isatty(STDERR_FILENO);
    // Its progress, for the viewer's counters: at the start and after each episode.
    auto publish = [&] {
      wire::Envelope envelope;
      envelope.set_protocol_major(kProtocolMajor);
      *envelope.mutable_mind() = bot.publicMind();
      client.sendEnvelope(envelope);
    };
    publish();
    while (!bot.finished()) {
      const wire::Percept p = nextPercept(client);
      sim = p.time();
      if (const auto ended = bot.onPercept(p, client)) {
        publish();
        if (log) log << ended->toJson().dump() << std::endl;
        std::cerr << (tty ? "\r\033[K" : "") << bot.progressLine() << (tty ? "" : "\n")
                  << std::flush;
      }
    }
    // A second more, so that the agent perceives the last reward (in lockstep
    // the world stops when the teacher leaves).
    for (int i = 0; i < 10; ++i) bot.onPercept(nextPercept(client), client);
    if (tty) std::cerr << "\n";
    const nlohmann::json summary =
        bot.summary(sim, std::chrono::duration<double>(Clock::now() - start).count());
    std::cout << summary.dump() << std::endl;
    if (vm.count("summary"))
      std::ofstream(vm["summary"].as<std::string>()) << summary.dump(2) << "\n";
    return bot.criterionMet() ? kExitOk : kExitFailure;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "teacher-bot") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "teacher-bot") << e.what();
    return kExitFailure;
  }
}
