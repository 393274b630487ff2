#include "common/TokenFile.h"

#include <algorithm>

#include "common/ConfigReader.h"

namespace fetchworld {

std::string readTokenFile(const std::string& path) {
  std::string text = ConfigReader::readFile(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw ConfigError(path, "", "holds no token");
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

bool constantTimeEqual(std::string_view a, std::string_view b) {
  // Every byte of the longer is looked at, whatever the lengths and contents.
  const std::size_t n = std::max(a.size(), b.size());
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  return diff == 0;
}

}  // namespace fetchworld
