#include "ServerProcess.h"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <stdexcept>
#include <thread>

#include "TestPaths.h"

namespace fetchworld::test {

std::vector<std::string> ServerProcess::command(std::vector<std::string> args) {
  args.insert(args.begin(), {FETCHWORLD_SIMSERVER_EXE, "--port", "0"});
  return args;
}

ServerProcess::ServerProcess(std::vector<std::string> args, bool own_session)
    : child_(command(std::move(args)), /*pipe_stdout=*/true, own_session) {
  // Read the "listening on HOST:PORT" line.
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    pollfd pfd{child_.stdoutFd(), POLLIN, 0};
    if (poll(&pfd, 1, 100) <= 0) continue;
    char buf[256];
    const ssize_t n = read(child_.stdoutFd(), buf, sizeof buf);
    if (n <= 0) break;
    line.append(buf, static_cast<std::size_t>(n));
  }
  if (const auto nl = line.find('\n'); nl != std::string::npos) {
    stdout_rest_ = line.substr(nl + 1);
    line.resize(nl);
  }
  const auto colon = line.rfind(':');
  if (line.rfind("listening on ", 0) != 0 || colon == std::string::npos) {
    child_.stop();
    throw std::runtime_error("simserver did not start (stdout: '" + line + "', log " +
                             child_.logPath() + ")");
  }
  port_ = static_cast<std::uint16_t>(std::stoi(line.substr(colon + 1)));
}

std::uint16_t ServerProcess::httpPort() {
  const std::regex line("viewer on http://[0-9.]+:([0-9]+)/");
  std::smatch m;
  for (int i = 0; i < 250; ++i) {
    const std::string out = readStdout();
    if (std::regex_search(out, m, line)) return static_cast<std::uint16_t>(std::stoi(m[1]));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error("simserver printed no 'viewer on' line (log " + child_.logPath() + ")");
}

bool ServerProcess::waitForExit(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    readStdout();  // keep the pipe drained so the child never blocks on it
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::string ServerProcess::readStdout() {
  pollfd pfd{child_.stdoutFd(), POLLIN, 0};
  while (poll(&pfd, 1, 0) > 0) {
    char buf[4096];
    const ssize_t n = read(child_.stdoutFd(), buf, sizeof buf);
    if (n <= 0) break;
    stdout_rest_.append(buf, static_cast<std::size_t>(n));
  }
  return stdout_rest_;
}

}  // namespace fetchworld::test
