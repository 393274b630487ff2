#pragma once
// The files the HTTP side serves: URL paths mapped onto a few folders, and
// nothing outside them (no "..", no symlink out, no hidden files).

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fetchworld::sim {

class StaticFiles {
 public:
  // (URL prefix, folder): "/three/" -> /usr/share/javascript/three. A target
  // of exactly "/" is index.html of the mount whose prefix is "/".
  explicit StaticFiles(std::vector<std::pair<std::string, std::string>> mounts);

  struct Found {
    std::string path;          // the file on disk
    std::string content_type;  // from its extension
  };
  enum class Refusal { kNotFound, kForbidden };
  // The file for an HTTP request target (query and fragment ignored), or why not.
  std::variant<Found, Refusal> resolve(const std::string& target) const;

 private:
  std::vector<std::pair<std::string, std::string>> mounts_;  // longest prefix first
};

// "a%20b" -> "a b"; nullopt for a malformed escape or an encoded NUL or slash.
std::optional<std::string> percentDecode(const std::string& text);

}  // namespace fetchworld::sim
