// libFuzzer target: the length-prefixed frame decoder and the Envelope it
// yields, as the server reads a client's bytes in arbitrary pieces.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <google/protobuf/stubs/logging.h>

#include "common/Commands.h"
#include "common/Framing.h"

// Protobuf logs every string field that is not UTF-8 before refusing the
// frame: at millions of inputs that is most of the run's time.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fetchworld::FrameDecoder decoder(1u << 20);
  std::size_t at = 0;
  // The first byte says how the rest is cut into reads.
  const std::size_t piece = size > 0 ? 1 + data[0] % 64 : 1;
  at = size > 0 ? 1 : 0;
  fetchworld::wire::Envelope envelope;
  while (at < size) {
    const std::size_t n = std::min(piece, size - at);
    decoder.feed(std::string_view(reinterpret_cast<const char*>(data + at), n));
    at += n;
    while (true) {
      const auto status = decoder.next(envelope);
      if (status != fetchworld::FrameDecoder::Status::kFrame) break;
      // What the server does first with a command: find it in the table.
      if (envelope.has_command()) (void)fetchworld::findCommand(envelope.command().action_case());
      (void)envelope.ByteSizeLong();
    }
  }
  return 0;
}
