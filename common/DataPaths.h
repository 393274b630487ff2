#pragma once
// Where the installed data files are (agent data, curricula, worlds): found
// from the running executable, at FETCHWORLD_DATA_FROM_BIN relative to its
// directory (share/fetchworld beside bin/ when installed; the build tree
// mirrors that with links to the source's data), so that no source path is
// baked into a binary.

#include <string>

namespace fetchworld {

// The data directory, e.g. /usr/local/share/fetchworld.
std::string dataDirectory();
// A file in it, e.g. dataFile("agent/agent.json").
std::string dataFile(const std::string& relative);

}  // namespace fetchworld
