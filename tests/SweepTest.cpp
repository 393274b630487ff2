// scripts/sweep, run as a user runs it: a few short runs through GNU
// parallel, gathered into one CSV; a second start runs nothing again; the
// Slurm job array it writes; and a bad description named by file and field.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "ChildProcess.h"
#include "TestPaths.h"

using namespace fetchworld;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// scripts/sweep with `args`, on this build's executables; its exit status.
int sweep(std::vector<std::string> args, std::string* stderr_text = nullptr) {
  std::vector<std::string> argv = {"/usr/bin/env", "BUILD_DIR=" FETCHWORLD_BUILD_DIR,
                                   FETCHWORLD_SOURCE_DIR "/scripts/sweep"};
  argv.insert(argv.end(), args.begin(), args.end());
  test::ChildProcess p(argv);
  for (int i = 0; i < 24000 && p.running(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const int status = p.stop();
  if (stderr_text) *stderr_text = slurp(p.logPath());
  return status;
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}
}  // namespace

TEST_CASE("a sweep runs seeds x tasks x learners through GNU parallel into one CSV", "[sweep]") {
  const std::string dir = "/tmp/fetchworld-sweep-test-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string description = dir + "/sweep.json";
  std::ofstream(description) << R"({"tasks": ["sit-on-command"], "learners": ["agentd", "random"],
                                   "seeds": [1, 2], "last_stage_episodes": 12})";
  const std::string out = dir + "/out";
  REQUIRE(sweep({description, "--out", out, "--jobs", "2", "--no-build"}) == 0);
  const std::string csv = slurp(out + "/results.csv");
  INFO(csv);
  REQUIRE(lines(csv) == 5);
  CHECK_THAT(csv, Catch::StartsWith("task,learner,seed,met,episodes,episodes_run,floor,"));
  // Measured: agentd meets sit-on-command's criterion in 10 episodes, the floor, for seeds 1
  // and 2 (seeds repeat exactly); random choices do not within 12.
  CHECK_THAT(csv, Catch::Contains("sit-on-command,agentd,1,True,10,10,10,"));
  CHECK_THAT(csv, Catch::Contains("sit-on-command,agentd,2,True,10,10,10,"));
  CHECK_THAT(csv, Catch::Contains("sit-on-command,random,1,False,,12,10,"));
  CHECK_THAT(csv, Catch::Contains("sit-on-command,random,2,False,,12,10,"));
  CHECK_THAT(slurp(out + "/summary.md"),
             Catch::Contains("| sit-on-command | 10 | 2/2 | 10 | 10 | 0/2 | - | - |"));
  CHECK(std::filesystem::exists(out + "/runs/sit-on-command/random/seed-2/episodes.jsonl"));
  CHECK(std::filesystem::file_size(out + "/curves-sit-on-command.png") > 1000);

  // Again into the same directory: GNU parallel's job log says all is done.
  const std::string joblog = slurp(out + "/joblog");
  REQUIRE(sweep({description, "--out", out, "--no-build"}) == 0);
  CHECK(slurp(out + "/joblog") == joblog);

  // The same sweep as a Slurm job array: one task per run, each a run-learning.
  REQUIRE(sweep({description, "--out", dir + "/slurm", "--slurm", "--dry-run", "--no-build"}) == 0);
  const std::string script = slurp(dir + "/slurm/sweep.sbatch");
  CHECK_THAT(script, Catch::Contains("#SBATCH --array=1-4\n"));
  CHECK_THAT(script, Catch::Contains("scripts/run-learning"));
  CHECK(lines(slurp(dir + "/slurm/runs.tsv")) == 4);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a bad sweep description is refused, naming the file and the field", "[sweep]") {
  const std::string dir = "/tmp/fetchworld-sweep-bad-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/bad.json";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"tasks": ["fetch"], "learners": ["sarsa"], "seeds": [1]})", "learners[0]"},
      {R"({"tasks": ["no-such-task"], "learners": ["q"], "seeds": [1]})", "tasks[0]"},
      {R"({"tasks": ["fetch"], "learners": ["q"], "seeds": [1.5]})", "seeds[0]"},
      {R"({"tasks": ["fetch"], "learners": ["q"], "seeds": [1], "last_stage_episodes": 0})",
       "last_stage_episodes"},
      {R"({"tasks": ["fetch"], "learners": ["q"], "seeds": [1], "seed": 2})", "seed: unknown"},
      {R"({"tasks": ["fetch"], "learners": ["q"], "seeds": [1]}, )", "not JSON"},
  };
  for (const auto& [text, field] : cases) {
    std::ofstream(path) << text;
    std::string err;
    INFO(text);
    CHECK(sweep({path, "--out", dir + "/out", "--no-build"}, &err) == 2);
    CHECK_THAT(err, Catch::Contains(path) && Catch::Contains(field));
  }
  std::filesystem::remove_all(dir);
}
