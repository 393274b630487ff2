#pragma once
// A TCP proxy between one client and simserver that reads the frames going
// each way, for tests of what a client does when the wire misbehaves: it
// forwards what the client sends as it is, and what the server sends through
// a filter that may change or drop parts of each envelope. Real sockets,
// real processes on both sides.

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "common/Asio.h"
#include "fetchworld.pb.h"

namespace fetchworld::test {

class FrameProxy {
 public:
  // Called on the proxy's threads: `up` with each envelope the client sends,
  // `down` with each the server sends (changed in place before it goes on).
  using Up = std::function<void(const wire::Envelope&)>;
  using Down = std::function<void(wire::Envelope&)>;
  FrameProxy(std::uint16_t server_port, Up up, Down down);
  ~FrameProxy();
  FrameProxy(const FrameProxy&) = delete;
  FrameProxy& operator=(const FrameProxy&) = delete;

  // Where the client connects.
  std::uint16_t port() const { return port_; }

 private:
  void serve(std::uint16_t server_port);
  // Copies frames from `from` to `to` until either closes.
  void forward(boost::asio::ip::tcp::socket& from, boost::asio::ip::tcp::socket& to, bool down);

  Up up_;
  Down down_;
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::ip::tcp::socket client_, server_;
  std::uint16_t port_ = 0;
  std::atomic<bool> stopping_{false};
  std::mutex sockets_;  // their setup, against the shutdown that ends the threads
  std::thread thread_;
};

}  // namespace fetchworld::test
