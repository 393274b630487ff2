// libFuzzer target: the curriculum parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/ConfigReader.h"
#include "teacher/Curriculum.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)fetchworld::teacher::Curriculum::parse(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const fetchworld::ConfigError&) {
  }
  return 0;
}
