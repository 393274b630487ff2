#pragma once
// Runs the real simserver executable as a child process on an ephemeral
// port, for integration tests; stops it (SIGTERM, then SIGKILL) when destroyed.

#include <cstdint>
#include <string>
#include <vector>

#include "ChildProcess.h"

namespace fetchworld::test {

class ServerProcess {
 public:
  // Starts simserver with `args` plus --port 0 and waits for its
  // "listening on" line. Throws std::runtime_error if it does not come.
  // own_session: see ChildProcess.
  explicit ServerProcess(std::vector<std::string> args = {}, bool own_session = false);

  std::uint16_t port() const { return port_; }
  // The HTTP port of a server started with --http, from its "viewer on" line;
  // throws std::runtime_error when that line does not come.
  std::uint16_t httpPort();
  bool running() { return child_.running(); }
  // Sends SIGTERM and waits; returns the exit status (or -signal).
  int stop() { return child_.stop(); }
  // Waits up to `seconds` for the process to exit by itself; true if it did.
  bool waitForExit(double seconds);
  // What the process printed on stdout after the "listening on" line.
  std::string readStdout();
  const std::string& logPath() const { return child_.logPath(); }
  pid_t pid() const { return child_.pid(); }

 private:
  static std::vector<std::string> command(std::vector<std::string> args);

  ChildProcess child_;
  std::uint16_t port_ = 0;
  std::string stdout_rest_;
};

}  // namespace fetchworld::test
