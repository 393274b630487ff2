#include "teacher/scripted/ScriptedDemo.h"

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
  wire::HelloOptions hello;
  hello.set_token(options.teacher_token);
  const wire::Welcome teacher_welcome =
      teacher_link.hello(wire::ROLE_TEACHER, "scripted-teacher", hello);
  agent_link.connect(options.host, options.port);
  const wire::Welcome welcome = agent_link.hello(wire::ROLE_AGENT, "scripted-fetcher");
  TeacherBot teacher(options.curriculum, teacher_welcome.avatar(), welcome.avatar());
  ScriptedFetcher fetcher(options.fetcher);
  double sim_time = 0;
  ScriptedDemoResult result;
  auto tally = [&result](const ScriptedFetcher& f) {
    result.lifts += f.lifts();
    result.rewards_received += f.rewardsReceived();
    result.agent_saw_only_polygons = result.agent_saw_only_polygons && f.sawOnlyPolygons();
  };
  while (!teacher.finished()) {
    const auto ended = teacher.onPercept(nextPercept(teacher_link, deadline), teacher_link);
    const wire::Percept ap = nextPercept(agent_link, deadline);
    fetcher.onPercept(ap, agent_link);
    sim_time = ap.time();
    if (ended) {
      progress << "episode " << ended->episode << " (" << ended->stage
               << "): " << (ended->success ? "success" : "timed out") << " in " << ended->seconds
               << " simulated s, reward " << ended->reward << std::endl;
      // A fresh episode: the fetcher waits for the next cue.
      tally(fetcher);
      fetcher = ScriptedFetcher(options.fetcher);
    }
  }
  // One more frame, so that the last reward reaches the agent.
  teacher.onPercept(nextPercept(teacher_link, deadline), teacher_link);
  fetcher.onPercept(nextPercept(agent_link, deadline), agent_link);
  tally(fetcher);
  result.episodes = static_cast<int>(teacher.episodes().size());
  for (const auto& r : teacher.episodes()) result.successes += r.success;
  result.criterion_met = teacher.criterionMet();
  result.sim_seconds = sim_time;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace fetchworld::teacher
