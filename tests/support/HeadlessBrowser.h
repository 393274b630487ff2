#pragma once
// A real browser for tests and benchmarks: Debian's headless Chromium,
// driven over the DevTools protocol (a WebSocket, with Boost.Beast), so a
// test can load a page, wait for what it shows, click, and take screenshots.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "ChildProcess.h"

namespace fetchworld::test {

class HeadlessBrowser {
 public:
  // Starts chromium (software WebGL, a fresh profile); throws std::runtime_error
  // when it cannot be started or does not offer its DevTools endpoint.
  HeadlessBrowser();
  ~HeadlessBrowser();
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

  // Opens a page of width x height CSS pixels.
  void open(const std::string& url, int width = 1200, int height = 700);
  // Loads another address in the open page.
  void navigate(const std::string& url);
  // The value of a JavaScript expression in the page; throws on a JavaScript error.
  nlohmann::json evaluate(const std::string& expression);
  // Evaluates until the expression is truthy; false after `seconds`.
  bool waitFor(const std::string& expression, double seconds);
  // The page as a PNG.
  std::string screenshot();

 private:
  nlohmann::json call(const std::string& method, nlohmann::json params, bool in_page = true);

  struct Socket;
  std::string profile_;
  std::unique_ptr<ChildProcess> chromium_;
  std::unique_ptr<Socket> socket_;
  std::string session_;
  int next_id_ = 1;
};

}  // namespace fetchworld::test
