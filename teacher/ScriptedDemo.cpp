#include "teacher/ScriptedDemo.h"

#include <chrono>

#include "common/Client.h"

namespace fetchworld::teacher {
namespace {
using Clock = std::chrono::steady_clock;

// The next percept, skipping replies and other envelopes.
wire::Percept nextPercept(Client& client, Clock::time_point deadline) {
  while (Clock::now() < deadline) {
    auto env = client.receive(std::chrono::milliseconds(1000));
    if (!env) continue;
    if (env->has_percept()) return env->percept();
    if (env->has_error() && env->error().fatal()) throw ServerError(env->error());
  }
  throw ClientError("no percept from the server before the deadline");
}
}  // namespace

ScriptedDemoResult runScriptedDemo(const ScriptedDemoOptions& options, std::ostream& progress) {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(options.max_wall_seconds));
  Client teacher_link, agent_link;
  teacher_link.connect(options.host, options.port);
  teacher_link.hello(wire::ROLE_TEACHER, "scripted-teacher");
  agent_link.connect(options.host, options.port);
  const wire::Welcome welcome = agent_link.hello(wire::ROLE_AGENT, "scripted-fetcher");
  ScriptedTeacherOptions teacher_options = options.teacher;
  if (!welcome.avatar().empty()) teacher_options.agent = welcome.avatar();
  ScriptedTeacher teacher(teacher_options);
  ScriptedFetcher fetcher(options.fetcher);
  std::size_t reported = 0;
  double sim_time = 0;
  ScriptedDemoResult result;
  auto tally = [&result](const ScriptedFetcher& f) {
    result.lifts += f.lifts();
    result.rewards_received += f.rewardsReceived();
    result.agent_saw_only_polygons = result.agent_saw_only_polygons && f.sawOnlyPolygons();
  };
  while (!teacher.finished()) {
    const wire::Percept tp = nextPercept(teacher_link, deadline);
    teacher.onPercept(tp, teacher_link);
    const wire::Percept ap = nextPercept(agent_link, deadline);
    fetcher.onPercept(ap, agent_link);
    sim_time = ap.time();
    // A fresh episode: the fetcher waits for the next cue.
    if (teacher.results().size() > reported) {
      const auto& r = teacher.results().back();
      progress << "episode " << r.episode << "/" << options.teacher.episodes << ": "
               << (r.success ? "returned" : "timed out") << " in " << r.seconds
               << " simulated s, reward " << r.reward << std::endl;
      reported = teacher.results().size();
      tally(fetcher);
      fetcher = ScriptedFetcher(options.fetcher);
    }
  }
  // One more frame, so that the last reward reaches the agent.
  teacher.onPercept(nextPercept(teacher_link, deadline), teacher_link);
  fetcher.onPercept(nextPercept(agent_link, deadline), agent_link);
  tally(fetcher);
  result.episodes = static_cast<int>(teacher.results().size());
  for (const auto& r : teacher.results()) result.successes += r.success;
  result.sim_seconds = sim_time;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace fetchworld::teacher
