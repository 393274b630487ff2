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

#include "common/Framing.h"
#include "fetchworld.pb.h"
#include "simserver/net/ClientLink.h"

namespace fetchworld::sim {

class Connection : public ClientLink, public std::enable_shared_from_this<Connection> {
 public:
  using EnvelopeHandler = std::function<void(std::uint64_t id, wire::Envelope&&)>;
  using ClosedHandler = std::function<void(std::uint64_t id)>;

  Connection(boost::asio::ip::tcp::socket socket, std::uint64_t id, ConnectionLimits limits,
             std::shared_ptr<FrameBudget> budget, EnvelopeHandler on_envelope,
             ClosedHandler on_closed);

  void start();
  void send(std::shared_ptr<const std::string> frame, bool is_percept) override;
  void sendFatal(const wire::Error& error) override;
  void close() override;

  std::uint64_t id() const { return id_; }
  const std::shared_ptr<ConnectionCounters>& counters() const override { return counters_; }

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
  bool greeted_ = false;  // a Hello has arrived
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
