// libFuzzer target: the Atomese reader (what agentd --load and pln-query
// read), then writing the space back out.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "agent/atoms/Atomese.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fetchworld::agent::AtomSpace space;
  try {
    fetchworld::agent::readAtomese(space, std::string(reinterpret_cast<const char*>(data), size),
                                   "fuzz.scm");
  } catch (const fetchworld::agent::AtomeseError&) {
  }
  std::ostringstream out;
  fetchworld::agent::writeAtomese(space, out);
  return 0;
}
