#pragma once
// One client's TCP connection, on the I/O thread: reads frames, and writes
// through a bounded send queue in which a newer percept replaces older ones
// that have not gone out yet.

#include <atomic>
#include <chrono>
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

// What one client may cost the server. A client that exceeds the first
// three is closed with an Error; one that sends faster than the last two is
// read more slowly (TCP then slows the sender), never cut off for it.
struct ConnectionLimits {
  std::size_t max_frame_bytes = 1u << 20;  // a frame from an agent or the teacher
  // A frame from a client not yet welcomed (its Hello) or from an observer
  // (which may only wait): a large one is refused at its length prefix.
  std::size_t max_small_frame_bytes = 64u << 10;
  std::size_t max_queued_bytes = 8u << 20;  // unsent frames to the client
  std::size_t max_queued_percepts = 2;      // older unsent percepts are dropped
  double hello_timeout = 5.0;               // seconds to the first whole frame (the Hello)
  double frame_timeout = 10.0;              // seconds a begun frame may take to arrive whole
  std::size_t max_pending = 256;            // envelopes the simulation has not handled yet
  // Sustained rates, with a burst of as many: for observers and clients not
  // yet welcomed (who can only wait), and for agents and the teacher (far
  // above a lockstep agent at full speed, a command a frame).
  double max_envelopes_per_second = 100;
  double max_controller_envelopes_per_second = 100000;
};

// Bytes of unfinished client frames held by every connection together, and
// the most they may be: what a crowd of nearly complete frames cannot exceed.
struct FrameBudget {
  std::atomic<std::size_t> held{0};
  std::size_t limit = 32u << 20;
};

// Shared with the simulation thread, which reports it in each percept.
struct ConnectionCounters {
  std::atomic<std::uint64_t> percepts_dropped{0};
  std::atomic<std::uint64_t> bytes_sent{0};
  // Envelopes handed to the simulation that it has not handled yet.
  std::atomic<std::size_t> pending{0};
  // Set by the simulation once the client is welcomed as an agent or the teacher.
  std::atomic<bool> controller{false};
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  using EnvelopeHandler = std::function<void(std::uint64_t id, wire::Envelope&&)>;
  using ClosedHandler = std::function<void(std::uint64_t id)>;

  Connection(boost::asio::ip::tcp::socket socket, std::uint64_t id, ConnectionLimits limits,
             std::shared_ptr<FrameBudget> budget, EnvelopeHandler on_envelope,
             ClosedHandler on_closed);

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
  // Hands whole frames to the simulation while the client is within its
  // limits; then reads more, or waits a moment.
  void drain();
  // Keeps the budget's count of this connection's unfinished bytes current.
  void account();
  // Once a second: the Hello and frame deadlines.
  void watch();
  void writeNext();
  void finish();

  boost::asio::ip::tcp::socket socket_;
  std::uint64_t id_;
  ConnectionLimits limits_;
  EnvelopeHandler on_envelope_;
  ClosedHandler on_closed_;
  FrameDecoder decoder_;
  std::shared_ptr<FrameBudget> budget_;
  std::size_t accounted_ = 0;  // of budget_->held
  boost::asio::steady_timer pause_;
  boost::asio::steady_timer watchdog_;
  bool paused_ = false;
  bool greeted_ = false;  // a whole frame has arrived
  std::chrono::steady_clock::time_point started_, partial_since_, refilled_, closing_since_;
  double tokens_ = 0;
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
