// bench-soak: a long run of the default fetch (not a test). simserver
// (lockstep, full speed) and agentd run as processes; the teacher runs the
// default curriculum in this process and goes on teaching after the
// criterion, through EPISODES episodes in all. Every 100 episodes it prints
// the success rate of those 100, agentd's resident memory (from /proc), its
// atoms, implications and timeline events and its decision time per frame
// (median and p99 of its last 1,000 frames, from the Mind it publishes), and
// the simulated and wall seconds; at the end, how much each grew from the
// first report to the last.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "ChildProcess.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "common/Client.h"
#include "teacher/TeacherBot.h"

using namespace fetchworld;
using Clock = std::chrono::steady_clock;

namespace {
// The resident set of a process, in MB, from /proc/PID/status.
double residentMegabytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0;
}

struct Report {
  double rss = 0, atoms = 0, implications = 0, events = 0, median = 0, p99 = 0;
};
}  // namespace

int main(int argc, char** argv) {
  const int total = argc > 1 ? std::atoi(argv[1]) : 1000;
  if (total < 100) {
    std::fprintf(stderr, "bench-soak: EPISODES must be at least 100\n");
    return 2;
  }
  test::ServerProcess server(
      {"--lockstep", "--speed", "max", "--seed", "1", "--wait-clients", "2"});
  test::ChildProcess agent({FETCHWORLD_AGENTD_EXE, "--port", std::to_string(server.port()),
                            "--seed", "1", "--mind-rate", "4"});
  teacher::Curriculum curriculum =
      teacher::Curriculum::load(FETCHWORLD_CURRICULA_DIR "/fetch.json");
  int before_last = 0;
  for (std::size_t i = 0; i + 1 < curriculum.stages.size(); ++i) {
    before_last += curriculum.stages[i].episodes;
  }
  curriculum.stages.back().episodes = total - before_last;
  Client link;
  link.connect("127.0.0.1", server.port());
  const wire::Welcome welcome = link.hello(wire::ROLE_TEACHER, "bench-soak");
  std::string dog;
  for (const auto& a : welcome.world().avatars()) {
    if (a.role() == wire::ROLE_AGENT) dog = a.name();
  }
  teacher::TeacherBot bot(std::move(curriculum), welcome.avatar(), dog);
  bot.setStopAtCriterion(false);
  std::printf("bench-soak: %d episodes of the default fetch, agentd seed 1\n", total);
  std::printf("%8s %8s %9s %9s %12s %9s %10s %10s %9s %8s\n", "episodes", "success", "rss_MB",
              "atoms", "implications", "events", "frame_med", "frame_p99", "sim_s", "wall_s");
  const auto start = Clock::now();
  std::map<std::string, double> mind;  // the agent's latest counters
  double sim = 0;
  std::size_t reported = 0;
  Report first, last;
  while (!bot.finished()) {
    auto env = link.receive(std::chrono::milliseconds(30000));
    if (!env) {
      std::fprintf(stderr, "bench-soak: the server went quiet\n");
      return 1;
    }
    if (!env->has_percept()) continue;
    const wire::Percept& p = env->percept();
    sim = p.time();
    for (const auto& m : p.minds()) {
      if (m.avatar() == dog) {
        for (const auto& [key, value] : m.counters()) mind[key] = value;
      }
    }
    bot.onPercept(p, link);
    const auto& episodes = bot.episodes();
    if (episodes.size() >= reported + 100) {
      int successes = 0;
      for (std::size_t i = reported; i < reported + 100; ++i) successes += episodes[i].success;
      reported += 100;
      last = {residentMegabytes(agent.pid()), mind["atoms"],
              mind["implications"],           mind["events"],
              mind["frame_ms_median"],        mind["frame_ms_p99"]};
      if (reported == 100) first = last;
      std::printf("%8zu %7d%% %9.1f %9.0f %12.0f %9.0f %10.3f %10.3f %9.0f %8.1f\n", reported,
                  successes, last.rss, last.atoms, last.implications, last.events, last.median,
                  last.p99, sim, std::chrono::duration<double>(Clock::now() - start).count());
      std::fflush(stdout);
    }
  }
  auto ratio = [](double a, double b) { return a > 0 ? b / a : 0.0; };
  std::printf(
      "from episode 100 to %zu: rss x%.2f, atoms x%.2f, implications x%.2f, events x%.2f, "
      "frame median x%.2f, p99 x%.2f\n",
      reported, ratio(first.rss, last.rss), ratio(first.atoms, last.atoms),
      ratio(first.implications, last.implications), ratio(first.events, last.events),
      ratio(first.median, last.median), ratio(first.p99, last.p99));
  return agent.stop() == 0 ? 0 : 1;
}
