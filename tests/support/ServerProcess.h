#pragma once
// Runs the real simserver executable as a child process on an ephemeral
// port, for integration tests; stops it (SIGTERM, then SIGKILL) when destroyed.

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace fetchworld::test {

class ServerProcess {
 public:
  // Starts simserver with `args` plus --port 0 and waits for its
  // "listening on" line. Throws std::runtime_error if it does not come.
  explicit ServerProcess(std::vector<std::string> args = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::uint16_t port() const { return port_; }
  bool running();
  // Sends SIGTERM and waits; returns the exit status (or -signal).
  int stop();
  // Waits up to `seconds` for the process to exit by itself; true if it did.
  bool waitForExit(double seconds);
  // What the process printed on stdout after the "listening on" line.
  std::string readStdout();
  const std::string& logPath() const { return log_path_; }

 private:
  pid_t pid_ = -1;
  std::uint16_t port_ = 0;
  std::string log_path_;
  int stdout_fd_ = -1;
  std::string stdout_rest_;
  int status_ = 0;
};

}  // namespace fetchworld::test
