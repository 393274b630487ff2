#include "simserver/http/StaticFiles.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <system_error>

namespace fetchworld::sim {
namespace fs = std::filesystem;

namespace {
std::string contentType(const fs::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".png", "image/png"},
      {".svg", "image/svg+xml"},
      {".txt", "text/plain; charset=utf-8"}};
  const auto it = types.find(file.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool within(const fs::path& file, const fs::path& root) {
  const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return r == root.end();
}
}  // namespace

std::optional<std::string> percentDecode(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int hi = hexDigit(text[i + 1]), lo = hexDigit(text[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    const char c = static_cast<char>(hi * 16 + lo);
    // An encoded slash or NUL could smuggle a path past the segment checks.
    if (c == '\0' || c == '/' || c == '\\') return std::nullopt;
    out += c;
    i += 2;
  }
  return out;
}

StaticFiles::StaticFiles(std::vector<std::pair<std::string, std::string>> mounts)
    : mounts_(std::move(mounts)) {
  std::sort(mounts_.begin(), mounts_.end(),
            [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
}

std::variant<StaticFiles::Found, StaticFiles::Refusal> StaticFiles::resolve(
    const std::string& target) const {
  std::string path = target.substr(0, target.find_first_of("?#"));
  const auto decoded = percentDecode(path);
  if (!decoded || decoded->empty() || decoded->front() != '/') return Refusal::kForbidden;
  path = *decoded;
  for (const auto& [prefix, folder] : mounts_) {
    if (path.compare(0, prefix.size(), prefix) != 0) continue;
    std::string rest = path.substr(prefix.size());
    if (rest.empty() || rest.back() == '/') rest += "index.html";
    // Every segment must be a plain name: no "..", ".", empty or hidden one.
    std::size_t begin = 0;
    while (begin <= rest.size()) {
      const std::size_t end = std::min(rest.find('/', begin), rest.size());
      const std::string segment = rest.substr(begin, end - begin);
      if (segment.empty() || segment.front() == '.' || segment.find('\\') != std::string::npos) {
        return Refusal::kForbidden;
      }
      begin = end + 1;
    }
    std::error_code ec;
    const fs::path root = fs::canonical(folder, ec);
    if (ec) return Refusal::kNotFound;
    const fs::path file = fs::canonical(root / rest, ec);
    if (ec) return Refusal::kNotFound;
    // A symlink inside the folder may not lead out of it.
    if (!within(file, root)) return Refusal::kForbidden;
    if (!fs::is_regular_file(file, ec)) return Refusal::kNotFound;
    return Found{file.string(), contentType(file)};
  }
  return Refusal::kNotFound;
}

}  // namespace fetchworld::sim
