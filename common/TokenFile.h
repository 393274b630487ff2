#pragma once
// The teacher's secret: read from a file (so that it never shows in a process
// list) and compared in constant time.

#include <string>
#include <string_view>

namespace fetchworld {

// The file's text without surrounding white space. Throws ConfigError when
// the file cannot be read or holds no token.
std::string readTokenFile(const std::string& path);

// Equal, in a time that does not depend on where the two first differ.
bool constantTimeEqual(std::string_view a, std::string_view b);

}  // namespace fetchworld
