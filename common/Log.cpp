#include "common/Log.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <stdexcept>

namespace fetchworld::log {
namespace {
std::atomic<Level> g_level{Level::kInfo};
std::mutex g_mutex;
const char* name(Level level) {
  switch (level) {
    case Level::kError:
      return "error";
    case Level::kWarn:
      return "warn";
    case Level::kInfo:
      return "info";
    case Level::kDebug:
      return "debug";
  }
  return "?";
}
}  // namespace

void setLevel(Level level) {
  g_level = level;
}
Level level() {
  return g_level;
}

Level parseLevel(std::string_view text) {
  for (Level l : {Level::kError, Level::kWarn, Level::kInfo, Level::kDebug}) {
    if (text == name(l)) return l;
  }
  throw std::invalid_argument("unknown log level '" + std::string(text) +
                              "' (expected error, warn, info or debug)");
}

void write(Level level, std::string_view component, const std::string& message) {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t seconds = system_clock::to_time_t(now);
  const auto millis = duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  std::lock_guard lock(g_mutex);
  std::fprintf(stderr, "%02d:%02d:%02d.%03d %-5s %.*s: %s\n", utc.tm_hour, utc.tm_min, utc.tm_sec,
               static_cast<int>(millis), name(level), static_cast<int>(component.size()),
               component.data(), message.c_str());
}

}  // namespace fetchworld::log
