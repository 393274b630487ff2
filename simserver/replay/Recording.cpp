#include "simserver/replay/Recording.h"

#include <cstring>
#include <iterator>
#include <stdexcept>

#include "common/ConfigReader.h"
#include "common/Framing.h"
#include "common/Log.h"

namespace fetchworld::sim {

namespace {
std::string lengthPrefixed(const std::string& bytes) {
  const auto n = static_cast<std::uint32_t>(bytes.size());
  std::string out = {static_cast<char>(n >> 24), static_cast<char>(n >> 16),
                     static_cast<char>(n >> 8), static_cast<char>(n)};
  return out + bytes;
}
}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, const wire::RecordingHeader& header)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("--record " + path + ": cannot create the file");
  out_ << kRecordingMagic << lengthPrefixed(header.SerializeAsString());
  out_.flush();
  if (!out_) throw std::runtime_error("--record " + path + ": cannot write the header");
}

RecordingWriter::~RecordingWriter() {
  if (!failed_) out_.flush();
}

void RecordingWriter::append(const std::string& frame) {
  if (failed_) return;
  out_.write(frame.data(), static_cast<std::streamsize>(frame.size()));
  ++frames_;
  // Written through at once in small runs too: a run killed hard keeps its frames.
  if (frames_ % 16 == 0) out_.flush();
  if (!out_) {
    failed_ = true;
    FW_LOG(kError, "record") << path_ << ": write failed after " << frames_
                             << " frames; recording stops, the run goes on";
  }
}

Recording Recording::load(const std::string& path) {
  ConfigReader::requireFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open the file");
  // The magic first, so that what is not a recording (a large file, /dev/zero) is not read whole.
  const std::size_t magic = std::strlen(kRecordingMagic);
  std::string bytes(magic, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(magic));
  if (in.gcount() != static_cast<std::streamsize>(magic) ||
      bytes.compare(0, magic, kRecordingMagic) != 0) {
    throw ConfigError(path, "",
                      "not a fetchworld recording (no '" + std::string(kRecordingMagic, magic - 1) +
                          "' at its start)");
  }
  bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  Recording r;
  std::size_t at = magic;
  auto next = [&](std::string& payload) {
    if (at == bytes.size()) return false;
    if (bytes.size() - at < 4) {
      throw ConfigError(path, "", "a frame's length is cut off at byte " + std::to_string(at));
    }
    const std::uint32_t n = (std::uint32_t(std::uint8_t(bytes[at])) << 24) |
                            (std::uint32_t(std::uint8_t(bytes[at + 1])) << 16) |
                            (std::uint32_t(std::uint8_t(bytes[at + 2])) << 8) |
                            std::uint32_t(std::uint8_t(bytes[at + 3]));
    if (n > kMaxFrameBytes || bytes.size() - at - 4 < n) {
      throw ConfigError(path, "",
                        "the frame at byte " + std::to_string(at) + " is cut off or too long (" +
                            std::to_string(n) + " bytes)");
    }
    payload = bytes.substr(at + 4, n);
    at += 4 + n;
    return true;
  };
  std::string payload;
  if (!next(payload) || !r.header_.ParseFromString(payload)) {
    throw ConfigError(path, "", "no readable RecordingHeader after the magic");
  }
  if (r.header_.format_version() != kRecordingFormat) {
    throw ConfigError(path, "",
                      "recording format " + std::to_string(r.header_.format_version()) +
                          ", this server reads " + std::to_string(kRecordingFormat));
  }
  while (true) {
    const std::size_t frame_at = at;
    if (!next(payload)) break;
    wire::Envelope envelope;
    if (!envelope.ParseFromString(payload) || !envelope.has_percept()) {
      throw ConfigError(
          path, "", "the frame at byte " + std::to_string(frame_at) + " is not a percept Envelope");
    }
    r.frames_.push_back(std::make_shared<const std::string>(lengthPrefixed(payload)));
    r.percepts_.push_back(envelope.percept());
  }
  if (r.frames_.empty()) throw ConfigError(path, "", "no frames recorded");
  return r;
}

}  // namespace fetchworld::sim
