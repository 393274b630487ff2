#include "common/Framing.h"

#include <stdexcept>

#include "common/Version.h"

namespace fetchworld {

std::string encodeFrame(const wire::Envelope& envelope) {
  const std::size_t size = envelope.ByteSizeLong();
  if (size > kMaxFrameBytes) {
    throw std::length_error("envelope of " + std::to_string(size) +
                            " bytes exceeds the frame limit of " + std::to_string(kMaxFrameBytes));
  }
  std::string out(4 + size, '\0');
  out[0] = static_cast<char>((size >> 24) & 0xff);
  out[1] = static_cast<char>((size >> 16) & 0xff);
  out[2] = static_cast<char>((size >> 8) & 0xff);
  out[3] = static_cast<char>(size & 0xff);
  if (!envelope.SerializeToArray(out.data() + 4, static_cast<int>(size))) {
    throw std::runtime_error("protobuf serialization failed");
  }
  return out;
}

namespace {
void appendVarint(std::string& out, std::uint64_t value) {
  while (value >= 0x80) {
    out += static_cast<char>((value & 0x7f) | 0x80);
    value >>= 7;
  }
  out += static_cast<char>(value);
}
}  // namespace

std::string encodePerceptFrame(const std::string& percept, std::uint64_t frames_dropped) {
  // Field numbers and wire types of proto/fetchworld.proto: Envelope.protocol_major
  // (1, varint), Envelope.percept (15, length-delimited), Percept.frames_dropped
  // (12, varint). A parser takes fields in any order.
  std::string tail;
  if (frames_dropped != 0) {
    tail += static_cast<char>(12 << 3);
    appendVarint(tail, frames_dropped);
  }
  std::string envelope;
  envelope += static_cast<char>(1 << 3);
  appendVarint(envelope, kProtocolMajor);
  envelope += static_cast<char>((15 << 3) | 2);
  appendVarint(envelope, percept.size() + tail.size());
  const std::size_t size = envelope.size() + percept.size() + tail.size();
  if (size > kMaxFrameBytes) {
    throw std::length_error("envelope of " + std::to_string(size) +
                            " bytes exceeds the frame limit of " + std::to_string(kMaxFrameBytes));
  }
  std::string out;
  out.reserve(4 + size);
  out += static_cast<char>((size >> 24) & 0xff);
  out += static_cast<char>((size >> 16) & 0xff);
  out += static_cast<char>((size >> 8) & 0xff);
  out += static_cast<char>(size & 0xff);
  out += envelope;
  out += percept;
  out += tail;
  return out;
}

FrameDecoder::FrameDecoder(std::size_t max_frame_bytes) : max_frame_bytes_(max_frame_bytes) {}

void FrameDecoder::feed(std::string_view bytes) {
  if (failed_ != Status::kNeedMore) return;
  // Compact lazily so that a long stream of small frames stays O(n).
  if (offset_ > 0 && offset_ >= buffer_.size() / 2) {
    buffer_.erase(0, offset_);
    offset_ = 0;
  }
  buffer_.append(bytes.data(), bytes.size());
}

FrameDecoder::Status FrameDecoder::next(wire::Envelope& out) {
  if (failed_ != Status::kNeedMore) return failed_;
  const std::size_t available = buffer_.size() - offset_;
  if (available < 4) return Status::kNeedMore;
  const auto* p = reinterpret_cast<const unsigned char*>(buffer_.data() + offset_);
  const std::size_t length = (std::size_t{p[0]} << 24) | (std::size_t{p[1]} << 16) |
                             (std::size_t{p[2]} << 8) | std::size_t{p[3]};
  if (length > max_frame_bytes_) {
    failed_ = Status::kTooLarge;
    error_ = "frame of " + std::to_string(length) + " bytes exceeds the limit of " +
             std::to_string(max_frame_bytes_);
    return failed_;
  }
  if (available < 4 + length) return Status::kNeedMore;
  out.Clear();
  if (!out.ParseFromArray(buffer_.data() + offset_ + 4, static_cast<int>(length))) {
    failed_ = Status::kUndecodable;
    error_ = "frame of " + std::to_string(length) + " bytes is not a valid Envelope";
    return failed_;
  }
  offset_ += 4 + length;
  return Status::kFrame;
}

}  // namespace fetchworld
