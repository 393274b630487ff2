#pragma once
// A program of this build run as a child process for an integration test,
// with its stderr in a log file; stopped with SIGTERM (then SIGKILL) when
// destroyed.

#include <sys/types.h>

#include <string>
#include <vector>

namespace fetchworld::test {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running();
  // SIGTERM, then SIGKILL after `grace` seconds; the exit status, or -signal.
  int stop(double grace = 5.0);
  void kill9();
  const std::string& logPath() const { return log_path_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  std::string log_path_;
};

}  // namespace fetchworld::test
