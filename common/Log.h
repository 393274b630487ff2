#pragma once
// Levelled logging to stderr, one line per message, safe from any thread.

#include <sstream>
#include <string>
#include <string_view>

namespace fetchworld::log {

enum class Level { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

void setLevel(Level level);
Level level();
// Accepts error | warn | info | debug; throws std::invalid_argument otherwise.
Level parseLevel(std::string_view name);
void write(Level level, std::string_view component, const std::string& message);

// Collects one message and writes it when destroyed.
class Line {
 public:
  Line(Level level, std::string_view component) : level_(level), component_(component) {}
  Line(const Line&) = delete;
  Line& operator=(const Line&) = delete;
  ~Line() { write(level_, component_, stream_.str()); }
  template <typename T>
  Line& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  Level level_;
  std::string_view component_;
  std::ostringstream stream_;
};

}  // namespace fetchworld::log

// The message is only formatted when its level is enabled.
#define FW_LOG(LEVEL, COMPONENT)                                    \
  if (::fetchworld::log::Level::LEVEL > ::fetchworld::log::level()) \
    ;                                                               \
  else                                                              \
    ::fetchworld::log::Line(::fetchworld::log::Level::LEVEL, COMPONENT)
