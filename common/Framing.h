#pragma once
// Length-prefixed framing: a 4-byte big-endian payload length, then one
// serialized wire::Envelope.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fetchworld.pb.h"

namespace fetchworld {

// Large enough for a polygon-vision frame of a 1000-object world.
inline constexpr std::size_t kMaxFrameBytes = 16u << 20;

std::string encodeFrame(const wire::Envelope& envelope);

// The frame of an Envelope (protocol_major kProtocolMajor, no request id)
// carrying a Percept already serialized without frames_dropped, with
// frames_dropped set: the bytes encodeFrame gives when the count is 0, and
// the count's field appended otherwise. Many observers' frames of one view
// then cost one serialization.
std::string encodePerceptFrame(const std::string& percept_without_dropped,
                               std::uint64_t frames_dropped);

// Incremental decoder for a byte stream that may split or merge frames
// arbitrarily. After an error it stays failed: the stream cannot be resynced.
class FrameDecoder {
 public:
  enum class Status { kNeedMore, kFrame, kTooLarge, kUndecodable };

  explicit FrameDecoder(std::size_t max_frame_bytes = kMaxFrameBytes);

  void feed(std::string_view bytes);

  // Decodes the next complete frame into `out`. kNeedMore when the buffered
  // bytes do not hold a whole frame yet.
  Status next(wire::Envelope& out);

  // Why the last next() failed, for an Error reply.
  const std::string& error() const { return error_; }
  std::size_t buffered() const { return buffer_.size() - offset_; }
  // Applies from the next frame on (a frame already begun is judged by it too).
  void setMaxFrameBytes(std::size_t bytes) { max_frame_bytes_ = bytes; }

 private:
  std::size_t max_frame_bytes_;
  std::string buffer_;
  std::size_t offset_ = 0;
  Status failed_ = Status::kNeedMore;
  std::string error_;
};

}  // namespace fetchworld
