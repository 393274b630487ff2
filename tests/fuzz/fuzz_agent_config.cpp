// libFuzzer target: the agent's data files as text: the miner's settings,
// the perceptual predicates and the object prototypes (agent.json itself
// names these files and the actions: its fields go through the same reader).
#include <cstddef>
#include <cstdint>
#include <string>

#include "agent/mining/MinerOptions.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/perception/Prototypes.h"
#include "common/ConfigReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)fetchworld::agent::MinerOptions::parse(text, "fuzz.json");
  } catch (const fetchworld::ConfigError&) {
  }
  try {
    (void)fetchworld::agent::PredicateSet::parse(text, "fuzz.json");
  } catch (const fetchworld::ConfigError&) {
  }
  try {
    (void)fetchworld::agent::PrototypeSet::parse(text, "fuzz.json");
  } catch (const fetchworld::ConfigError&) {
  }
  return 0;
}
