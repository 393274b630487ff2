#pragma once
// The recording format (proto/fetchworld.proto, RecordingHeader): a
// RecordingWriter appends a run's observer frames to a file as they are
// sent; a Recording reads one back for simserver --replay.

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "fetchworld.pb.h"

namespace fetchworld::sim {

inline constexpr char kRecordingMagic[] = "fetchworld-recording\n";
inline constexpr std::uint32_t kRecordingFormat = 1;

class RecordingWriter {
 public:
  // Creates (or truncates) the file and writes the header; throws
  // std::runtime_error naming the file when it cannot.
  RecordingWriter(const std::string& path, const wire::RecordingHeader& header);
  ~RecordingWriter();
  // Appends one encoded frame (encodeFrame). After a write error it logs
  // once and records no more: the run goes on.
  void append(const std::string& frame);
  std::uint64_t frames() const { return frames_; }

 private:
  std::string path_;
  std::ofstream out_;
  bool failed_ = false;
  std::uint64_t frames_ = 0;
};

class Recording {
 public:
  // Throws ConfigError naming the file and the byte offset of what is wrong.
  static Recording load(const std::string& path);

  const wire::RecordingHeader& header() const { return header_; }
  // The frames as written, each with its 4-byte length prefix.
  const std::vector<std::shared_ptr<const std::string>>& frames() const { return frames_; }
  // Each frame's percept, decoded.
  const std::vector<wire::Percept>& percepts() const { return percepts_; }

 private:
  wire::RecordingHeader header_;
  std::vector<std::shared_ptr<const std::string>> frames_;
  std::vector<wire::Percept> percepts_;
};

}  // namespace fetchworld::sim
