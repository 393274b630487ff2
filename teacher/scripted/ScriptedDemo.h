#pragma once
// Runs a TeacherBot and a ScriptedFetcher as two clients of one server.

#include <cstdint>
#include <ostream>
#include <string>

#include "teacher/TeacherBot.h"
#include "teacher/scripted/ScriptedFetcher.h"

namespace fetchworld::teacher {

struct ScriptedDemoOptions {
  std::string teacher_token;  // the server's teacher secret, if it requires one
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  Curriculum curriculum;
  FetcherOptions fetcher;
  double max_wall_seconds = 300;
};

struct ScriptedDemoResult {
  int episodes = 0;
  int successes = 0;
  int lifts = 0;
  int rewards_received = 0;
  double sim_seconds = 0;
  double wall_seconds = 0;
  bool agent_saw_only_polygons = true;
  bool criterion_met = false;
};

// Plays until the teacher's episodes are done; writes a line per episode to `progress`.
ScriptedDemoResult runScriptedDemo(const ScriptedDemoOptions& options, std::ostream& progress);

}  // namespace fetchworld::teacher
