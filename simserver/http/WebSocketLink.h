#pragma once
// A browser's client connection: the page's WebSocket speaks the same
// Envelopes as a TCP client, as protobuf's JSON mapping in text messages (or
// serialized Envelopes in binary ones). Limits, rates and roles are those of
// a TCP Connection; the JSON is made only for what is written, and percepts
// go out at most kMaxPerceptRate a second (newer ones replace waiting ones).

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "common/Asio.h"

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "simserver/net/ClientLink.h"
#include "simserver/net/ConnectionCounters.h"

namespace fetchworld::sim {

class WebSocketLink : public ClientLink, public std::enable_shared_from_this<WebSocketLink> {
 public:
  using Request = boost::beast::http::request<boost::beast::http::empty_body>;
  using EnvelopeHandler = std::function<void(std::uint64_t id, wire::Envelope&&)>;
  using ClosedHandler = std::function<void(std::uint64_t id)>;
  static constexpr double kMaxPerceptRate = 30;

  WebSocketLink(boost::beast::tcp_stream stream, std::uint64_t id, ConnectionLimits limits,
                EnvelopeHandler on_envelope, ClosedHandler on_closed);

  // Answers the upgrade request, then reads.
  void start(Request request);
  void send(std::shared_ptr<const std::string> frame, bool is_percept) override;
  void sendFatal(const wire::Error& error) override;
  void close() override;
  const std::shared_ptr<ConnectionCounters>& counters() const override { return counters_; }

 private:
  struct Outgoing {
    std::shared_ptr<const std::string> frame;
    bool is_percept;
  };
  void readNext();
  void received(const std::string& message, bool binary);
  void writeNext();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  std::uint64_t id_;
  ConnectionLimits limits_;
  EnvelopeHandler on_envelope_;
  ClosedHandler on_closed_;
  boost::beast::flat_buffer in_;
  boost::asio::steady_timer pause_, pace_, hello_deadline_;
  std::deque<Outgoing> queue_;
  std::string out_;  // the message being written
  bool open_ = false;
  bool writing_ = false;
  bool greeted_ = false;
  bool closing_ = false;
  bool closed_ = false;
  double tokens_ = 0;
  std::chrono::steady_clock::time_point refilled_, last_percept_;
  std::shared_ptr<ConnectionCounters> counters_ = std::make_shared<ConnectionCounters>();
};

}  // namespace fetchworld::sim
