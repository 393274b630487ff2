#pragma once
// One client's TCP connection, on the I/O thread: reads frames, and writes
// through a bounded send queue in which a newer percept replaces older ones
// that have not gone out yet.

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/Asio.h"

#include "common/Frame.h"
#include "fetchworld.pb.h"

namespace fetchworld::sim {

struct ConnectionLimits {
  std::size_t max_frame_bytes = kMaxFrameBytes;
  std::size_t max_queued_bytes = 64u << 20;  // past this the client is cut off
  std::size_t max_queued_percepts = 2;       // older unsent percepts are dropped
};

// Shared with the simulation thread, which reports it in each percept.
struct ConnectionCounters {
  std::atomic<std::uint64_t> percepts_dropped{0};
  std::atomic<std::uint64_t> bytes_sent{0};
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  using EnvelopeHandler = std::function<void(std::uint64_t id, wire::Envelope&&)>;
  using ClosedHandler = std::function<void(std::uint64_t id)>;

  Connection(boost::asio::ip::tcp::socket socket, std::uint64_t id, ConnectionLimits limits,
             EnvelopeHandler on_envelope, ClosedHandler on_closed);

  void start();
  // Queues an encoded frame. A percept may be dropped in favour of a newer one.
  void send(std::shared_ptr<const std::string> frame, bool is_percept);
  // Sends an Error and closes once it is written; reads stop at once.
  void sendFatal(const wire::Error& error);
  void close();

  std::uint64_t id() const { return id_; }
  const std::shared_ptr<ConnectionCounters>& counters() const { return counters_; }

 private:
  struct Outgoing {
    std::shared_ptr<const std::string> frame;
    bool is_percept;
  };
  void readMore();
  void writeNext();
  void finish();

  boost::asio::ip::tcp::socket socket_;
  std::uint64_t id_;
  ConnectionLimits limits_;
  EnvelopeHandler on_envelope_;
  ClosedHandler on_closed_;
  FrameDecoder decoder_;
  std::array<char, 64 * 1024> buffer_{};
  std::deque<Outgoing> queue_;
  std::size_t queued_bytes_ = 0;
  std::size_t in_flight_ = 0;  // frames at the front of queue_ being written now
  static constexpr std::size_t kMaxGather = 64;
  bool closing_ = false;  // no more reads; close after the queue drains
  bool closed_ = false;
  std::shared_ptr<ConnectionCounters> counters_ = std::make_shared<ConnectionCounters>();
};

}  // namespace fetchworld::sim
