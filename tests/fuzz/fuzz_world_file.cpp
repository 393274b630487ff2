// libFuzzer target: the world file parser. Any input is parsed or refused
// with a ConfigError, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/ConfigReader.h"
#include "simserver/world/WorldSpec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto spec = fetchworld::sim::WorldSpec::parse(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    (void)spec.stepsPerPercept();
  } catch (const fetchworld::ConfigError&) {
  }
  return 0;
}
