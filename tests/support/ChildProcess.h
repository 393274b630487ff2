#pragma once
// A program of this build run as a child process for an integration test:
// its stderr (and its stdout, unless piped back) go to a log file; it is
// stopped with SIGTERM, then SIGKILL, when destroyed.

#include <sys/types.h>

#include <string>
#include <vector>

namespace fetchworld::test {

class ChildProcess {
 public:
  // With pipe_stdout, the child's stdout can be read through stdoutFd().
  // With own_session, the child is a session of its own, as a daemon is: the
  // kernel's autogroup scheduling then weighs it against this process's
  // threads as one group against another, not thread against thread.
  explicit ChildProcess(std::vector<std::string> argv, bool pipe_stdout = false,
                        bool own_session = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running();
  // SIGTERM, then SIGKILL after `grace` seconds; the exit status, or -signal.
  int stop(double grace = 5.0);
  void kill9();
  int stdoutFd() const { return stdout_fd_; }
  const std::string& logPath() const { return log_path_; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  int stdout_fd_ = -1;
  std::string log_path_;
};

}  // namespace fetchworld::test
