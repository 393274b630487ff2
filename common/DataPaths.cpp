#include "common/DataPaths.h"

#include <filesystem>
#include <system_error>

namespace fetchworld {

std::string dataDirectory() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  // Without /proc, relative to the working directory: still no source path.
  const std::filesystem::path bin = error ? std::filesystem::path(".") : exe.parent_path();
  return (bin / FETCHWORLD_DATA_FROM_BIN).lexically_normal().string();
}

std::string dataFile(const std::string& relative) {
  return (std::filesystem::path(dataDirectory()) / relative).string();
}

}  // namespace fetchworld
