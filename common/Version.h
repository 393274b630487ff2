#pragma once

namespace fetchworld {

// A major mismatch is refused at Hello; minor versions only add fields.
inline constexpr unsigned kProtocolMajor = 1;
inline constexpr unsigned kProtocolMinor = 4;
inline constexpr const char* kVersion = FETCHWORLD_VERSION;

}  // namespace fetchworld
