// Bad flags and bad input files, given to the real executables: each exits 2
// at once, with a message naming the flag or the file, and never wraps,
// hangs or reads what it should not (a directory, /dev/zero).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "ChildProcess.h"
#include "TestPaths.h"

using namespace fetchworld;
namespace fs = std::filesystem;

namespace {

struct Ended {
  int status;
  std::string log;
};

// Runs `argv` to its end (at most `seconds`): its exit status (-1000: still running) and log.
Ended run(std::vector<std::string> argv, double seconds = 20) {
  test::ChildProcess child(std::move(argv));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = -1000;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!child.running()) {
      status = child.stop();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::ifstream in(child.logPath());
  return {status,
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

void refused(std::vector<std::string> argv, const std::string& says) {
  std::string line;
  for (const auto& a : argv) line += a + " ";
  INFO(line);
  const Ended e = run(std::move(argv));
  CHECK(e.status == 2);
  CHECK_THAT(e.log, Catch::Contains(says));
}

}  // namespace

TEST_CASE("a negative or malformed --seed is refused, not wrapped", "[integration][bad-input]") {
  refused({FETCHWORLD_SIMSERVER_EXE, "--seed", "-5"}, "--seed must be a whole number");
  refused({FETCHWORLD_AGENTD_EXE, "--port", "7", "--seed", "-5"}, "not '-5'");
  refused({FETCHWORLD_TEACHER_EXE, "--port", "7", "--seed", "1x"}, "--seed must be");
  refused({FETCHWORLD_BASELINE_EXE, "--port", "7", "--seed", "-1"}, "--seed must be");
}

TEST_CASE("a port out of range names the flag", "[integration][bad-input]") {
  refused({FETCHWORLD_SIMSERVER_EXE, "--port", "-1"},
          "--port must be a port from 0 to 65535, not -1");
  refused({FETCHWORLD_SIMSERVER_EXE, "--http", "70000"}, "--http must be a port from 0 to 65535");
  refused({FETCHWORLD_AGENTD_EXE, "--port", "70000"}, "--port must be a port from 1 to 65535");
  refused({FETCHWORLD_AGENTD_EXE, "--port", "7", "--mind-rate", "-1"}, "--mind-rate");
}

TEST_CASE("a directory given as an input file is named as one", "[integration][bad-input]") {
  const std::string dir = fs::temp_directory_path().string();
  refused({FETCHWORLD_SIMSERVER_EXE, "--world", dir}, dir + ": is a directory, not a file");
  refused({FETCHWORLD_SIMSERVER_EXE, "--replay", dir}, dir + ": is a directory, not a file");
  refused({FETCHWORLD_AGENTD_EXE, "--port", "7", "--config", dir}, "is a directory, not a file");
  refused({FETCHWORLD_TEACHER_EXE, "--port", "7", "--curriculum", dir}, "is a directory");
  // A replay checks a file's start before reading it whole: /dev/zero is refused at once.
  refused({FETCHWORLD_SIMSERVER_EXE, "--replay", "/dev/zero"}, "not a fetchworld recording");
}

TEST_CASE("agentd exits 2 for a bad file or field its configuration names",
          "[integration][bad-input]") {
  const fs::path dir =
      fs::temp_directory_path() / ("fetchworld-bad-agent-" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const auto& f : fs::directory_iterator(FETCHWORLD_AGENT_DATA_DIR)) {
    fs::copy_file(f.path(), dir / f.path().filename(), fs::copy_options::overwrite_existing);
  }
  const std::string config = (dir / "agent.json").string();
  std::ofstream(dir / "action-axioms.scm", std::ios::app) << "(EvaluationLink (stv 1\n";
  refused({FETCHWORLD_AGENTD_EXE, "--port", "7", "--config", config},
          (dir / "action-axioms.scm").string() + ":");
  fs::copy_file(fs::path(FETCHWORLD_AGENT_DATA_DIR) / "action-axioms.scm",
                dir / "action-axioms.scm", fs::copy_options::overwrite_existing);
  {
    std::ifstream in(config);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string goal = "\"goal\": \"(EvaluationLink (PredicateNode \\\"Reward\\\"))\"";
    REQUIRE(text.find(goal) != std::string::npos);
    text.replace(text.find(goal), goal.size(), "\"goal\": \"(EvaluationLink (PredicateNode\"");
    std::ofstream(config) << text;
  }
  refused({FETCHWORLD_AGENTD_EXE, "--port", "7", "--config", config}, config + ": goal:");
  fs::remove_all(dir);
}

TEST_CASE("a teacher's token that no client could send is refused at start",
          "[integration][bad-input]") {
  const std::string file = fs::temp_directory_path() / ("fw-token-" + std::to_string(getpid()));
  auto tokenIs = [&](const std::string& text) { std::ofstream(file, std::ios::binary) << text; };
  tokenIs("  \n");
  refused({FETCHWORLD_SIMSERVER_EXE, "--teacher-token-file", file}, file + ": holds no token");
  tokenIs("caf\xc3\xa9-ok-but-\xff\xfe");
  refused({FETCHWORLD_SIMSERVER_EXE, "--teacher-token-file", file}, "is not UTF-8 text");
  refused({FETCHWORLD_TEACHER_EXE, "--port", "7", "--token-file", file}, "is not UTF-8 text");
  tokenIs("\xed\xa0\x80");  // a surrogate, which UTF-8 may not carry
  refused({FETCHWORLD_SIMSERVER_EXE, "--teacher-token-file", file}, "is not UTF-8 text");
  tokenIs(std::string(5000, 'k'));
  refused({FETCHWORLD_SIMSERVER_EXE, "--teacher-token-file", file}, "the token has 5000 bytes");
  refused({FETCHWORLD_SIMSERVER_EXE, "--teacher-token-file", fs::temp_directory_path().string()},
          "is a directory, not a file");
  fs::remove(file);
}

TEST_CASE("a world too large to start in seconds is refused at once", "[integration][bad-input]") {
  // A million objects once kept simserver busy past 60 s without a word.
  const std::string file = fs::temp_directory_path() / ("fw-world-" + std::to_string(getpid()));
  {
    std::ofstream out(file);
    out << R"({"objects": [)";
    for (int i = 0; i < 10001; ++i) out << (i ? ",{}" : "{}");
    out << R"(], "avatars": []})";
  }
  refused({FETCHWORLD_SIMSERVER_EXE, "--world", file},
          "objects: has 10001 objects; a world has at most 10000");
  fs::remove(file);
  // Nor is an endless file read whole.
  refused({FETCHWORLD_SIMSERVER_EXE, "--world", "/dev/zero"}, "/dev/zero: is larger than 16 MiB");
  refused({FETCHWORLD_TEACHER_EXE, "--port", "7", "--curriculum", "/dev/zero"},
          "is larger than 16 MiB");
}
