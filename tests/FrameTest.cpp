// Tests common/Frame: length-prefixed protobuf framing.
#include <catch2/catch.hpp>

#include "common/Framing.h"
#include "common/Version.h"

using namespace fetchworld;

namespace {
wire::Envelope sayEnvelope(std::uint64_t id, const std::string& text) {
  wire::Envelope e;
  e.set_protocol_major(1);
  e.set_request_id(id);
  e.mutable_command()->mutable_say()->set_text(text);
  return e;
}
}  // namespace

TEST_CASE("a frame is a 4-byte big-endian length and the envelope") {
  const std::string frame = encodeFrame(sayEnvelope(7, "fetch"));
  const std::size_t payload = frame.size() - 4;
  CHECK(static_cast<unsigned char>(frame[0]) == ((payload >> 24) & 0xff));
  CHECK(static_cast<unsigned char>(frame[3]) == (payload & 0xff));
  wire::Envelope back;
  REQUIRE(back.ParseFromString(frame.substr(4)));
  CHECK(back.command().say().text() == "fetch");
}

TEST_CASE("the decoder reassembles frames split at every byte") {
  const std::string frame = encodeFrame(sayEnvelope(42, "hello world"));
  FrameDecoder decoder;
  wire::Envelope out;
  for (std::size_t i = 0; i + 1 < frame.size(); ++i) {
    decoder.feed(frame.substr(i, 1));
    REQUIRE(decoder.next(out) == FrameDecoder::Status::kNeedMore);
  }
  decoder.feed(frame.substr(frame.size() - 1));
  REQUIRE(decoder.next(out) == FrameDecoder::Status::kFrame);
  CHECK(out.request_id() == 42);
  CHECK(decoder.next(out) == FrameDecoder::Status::kNeedMore);
}

TEST_CASE("the decoder splits merged frames in order") {
  std::string stream;
  for (int i = 1; i <= 100; ++i) stream += encodeFrame(sayEnvelope(i, std::string(i, 'x')));
  FrameDecoder decoder;
  // Feed in uneven chunks that straddle frame boundaries.
  for (std::size_t at = 0; at < stream.size(); at += 37) decoder.feed(stream.substr(at, 37));
  wire::Envelope out;
  for (int i = 1; i <= 100; ++i) {
    REQUIRE(decoder.next(out) == FrameDecoder::Status::kFrame);
    CHECK(out.request_id() == static_cast<std::uint64_t>(i));
    CHECK(out.command().say().text().size() == static_cast<std::size_t>(i));
  }
  CHECK(decoder.next(out) == FrameDecoder::Status::kNeedMore);
  CHECK(decoder.buffered() == 0);
}

TEST_CASE("an oversized length is refused before any payload arrives") {
  FrameDecoder decoder(1024);
  const char header[4] = {0, 0, 4, 1};  // 1025 bytes
  decoder.feed({header, 4});
  wire::Envelope out;
  REQUIRE(decoder.next(out) == FrameDecoder::Status::kTooLarge);
  CHECK_THAT(decoder.error(), Catch::Contains("1025") && Catch::Contains("1024"));
  // It stays failed: the stream cannot be resynchronised.
  decoder.feed(encodeFrame(sayEnvelope(1, "x")));
  CHECK(decoder.next(out) == FrameDecoder::Status::kTooLarge);
}

TEST_CASE("garbage bytes are reported as undecodable") {
  FrameDecoder decoder;
  const std::string garbage = std::string("\0\0\0\x08", 4) + "\xff\xff\xff\xff\xff\xff\xff\xff";
  decoder.feed(garbage);
  wire::Envelope out;
  REQUIRE(decoder.next(out) == FrameDecoder::Status::kUndecodable);
  CHECK_THAT(decoder.error(), Catch::Contains("not a valid Envelope"));
}

TEST_CASE("encoding refuses an envelope over the frame limit") {
  wire::Envelope e = sayEnvelope(1, std::string(kMaxFrameBytes + 1, 'x'));
  CHECK_THROWS_WITH(encodeFrame(e), Catch::Contains("exceeds the frame limit"));
}

TEST_CASE("a percept frame made from a serialized percept is the envelope's frame") {
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  wire::Percept& p = *envelope.mutable_percept();
  p.set_frame(300);
  p.set_time(30.5);
  p.add_objects()->set_id("ball");
  p.add_minds()->set_summary("thinking");
  const std::string percept = p.SerializeAsString();
  CHECK(encodePerceptFrame(percept, 0) == encodeFrame(envelope));
  for (const std::uint64_t dropped : {1ull, 127ull, 128ull, 300000ull, ~0ull}) {
    const std::string frame = encodePerceptFrame(percept, dropped);
    FrameDecoder decoder;
    decoder.feed(frame);
    wire::Envelope back;
    REQUIRE(decoder.next(back) == FrameDecoder::Status::kFrame);
    CHECK(back.protocol_major() == kProtocolMajor);
    CHECK(back.percept().frames_dropped() == dropped);
    CHECK(back.percept().frame() == 300);
    CHECK(back.percept().minds(0).summary() == "thinking");
    CHECK(back.percept().objects(0).id() == "ball");
  }
}
