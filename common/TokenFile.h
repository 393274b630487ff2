#pragma once
// The teacher's secret: read from a file (so that it never shows in a process
// list) and compared in constant time.

#include <cstddef>
#include <string>
#include <string_view>

namespace fetchworld {

// A token longer than this could not be sent: it is refused where it is read.
inline constexpr std::size_t kMaxTokenBytes = 1024;

// The file's text without surrounding white space. Throws ConfigError when
// the file cannot be read, holds no token, or one no client could send in a
// Hello (not UTF-8, which protobuf requires of a string, or over kMaxTokenBytes).
std::string readTokenFile(const std::string& path);

// Equal, in a time that does not depend on where the two first differ.
bool constantTimeEqual(std::string_view a, std::string_view b);

}  // namespace fetchworld
