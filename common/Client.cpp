#include "common/Client.h"

#include <poll.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <deque>

#include "common/Asio.h"

#include "common/Framing.h"
#include "common/Version.h"

namespace asio = boost::asio;
using asio::ip::tcp;

namespace fetchworld {

struct Client::Impl {
  asio::io_context io;
  tcp::socket socket{io};
  FrameDecoder decoder;
  std::array<char, 64 * 1024> buffer{};
  std::deque<wire::Envelope> pending;  // received while waiting for a reply
  std::uint64_t next_request_id = 1;

  // Runs the io_context until `done` or the deadline; cancels on timeout.
  template <typename Start>
  bool runFor(Duration timeout, bool& done, Start start) {
    io.restart();
    start();
    io.run_for(timeout);
    if (!done) {
      boost::system::error_code ignored;
      socket.cancel(ignored);
      io.restart();
      io.run();  // let the cancelled handler finish
    }
    return done;
  }

  std::optional<wire::Envelope> decodeOne() {
    wire::Envelope envelope;
    switch (decoder.next(envelope)) {
      case FrameDecoder::Status::kFrame:
        return envelope;
      case FrameDecoder::Status::kNeedMore:
        return std::nullopt;
      default:
        throw ClientError("bad frame from server: " + decoder.error());
    }
  }
};

Client::Client() : impl_(std::make_unique<Impl>()) {}
Client::~Client() = default;

void Client::connect(const std::string& host, std::uint16_t port, Duration timeout) {
  tcp::resolver resolver(impl_->io);
  boost::system::error_code ec;
  auto endpoints = resolver.resolve(host, std::to_string(port), ec);
  if (ec) throw ClientError("cannot resolve " + host + ": " + ec.message());
  bool done = false;
  boost::system::error_code result = asio::error::timed_out;
  impl_->runFor(timeout, done, [&] {
    asio::async_connect(impl_->socket, endpoints,
                        [&](const boost::system::error_code& e, const tcp::endpoint&) {
                          result = e;
                          done = true;
                        });
  });
  if (!done || result) {
    impl_->socket.close(ec);
    throw ClientError("cannot connect to " + host + ":" + std::to_string(port) + ": " +
                      (done ? result.message() : "timed out"));
  }
  impl_->socket.set_option(tcp::no_delay(true), ec);
}

wire::Welcome Client::hello(wire::Role role, const std::string& name,
                            const wire::HelloOptions& options, Duration timeout) {
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  auto* hello = envelope.mutable_hello();
  hello->set_protocol_major(kProtocolMajor);
  hello->set_protocol_minor(kProtocolMinor);
  hello->set_role(role);
  hello->set_name(name);
  *hello->mutable_options() = options;
  sendEnvelope(envelope);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left =
        std::chrono::duration_cast<Duration>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw ClientError("no Welcome from server within the timeout");
    auto reply = receive(left);
    if (!reply) continue;
    if (reply->has_welcome()) return reply->welcome();
    if (reply->has_error()) throw ServerError(reply->error());
  }
}

std::uint64_t Client::send(const wire::Command& command) {
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  envelope.set_request_id(impl_->next_request_id++);
  *envelope.mutable_command() = command;
  sendEnvelope(envelope);
  return envelope.request_id();
}

void Client::sendEnvelope(const wire::Envelope& envelope) {
  sendRaw(encodeFrame(envelope));
}

void Client::sendRaw(const std::string& bytes) {
  boost::system::error_code ec;
  asio::write(impl_->socket, asio::buffer(bytes), ec);
  if (ec) throw ClientError("send failed: " + ec.message());
}

std::optional<wire::Envelope> Client::receive(Duration timeout) {
  if (!impl_->pending.empty()) {
    auto front = std::move(impl_->pending.front());
    impl_->pending.pop_front();
    return front;
  }
  if (auto env = impl_->decodeOne()) return env;
  // poll(2) and a plain read: a receive per percept frame is the agent's hot
  // path, and this costs two system calls where an io_context round costs more.
  const int fd = impl_->socket.native_handle();
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd pfd{fd, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::max<long>(0, left.count())));
    if (ready < 0 && errno != EINTR)
      throw ClientError(std::string("poll: ") + std::strerror(errno));
    if (ready <= 0) {
      if (left.count() <= 0) return std::nullopt;
      continue;
    }
    boost::system::error_code ec;
    const std::size_t n = impl_->socket.read_some(asio::buffer(impl_->buffer), ec);
    if (n > 0) impl_->decoder.feed({impl_->buffer.data(), n});
    if (auto env = impl_->decodeOne()) return env;
    if (ec) throw ClientError("connection closed: " + ec.message());
  }
}

wire::CommandReply Client::awaitReply(std::uint64_t request_id, Duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::deque<wire::Envelope> kept;
  // Search the already-received envelopes first.
  for (auto it = impl_->pending.begin(); it != impl_->pending.end(); ++it) {
    if (it->has_reply() && it->request_id() == request_id) {
      auto reply = it->reply();
      impl_->pending.erase(it);
      return reply;
    }
  }
  std::swap(kept, impl_->pending);
  struct Restore {
    Impl& impl;
    std::deque<wire::Envelope>& kept;
    ~Restore() {
      for (auto it = impl.pending.begin(); it != impl.pending.end(); ++it) kept.push_back(*it);
      std::swap(kept, impl.pending);
    }
  } restore{*impl_, kept};
  while (true) {
    const auto left =
        std::chrono::duration_cast<Duration>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw ClientError("no reply to request " + std::to_string(request_id));
    }
    auto env = receive(left);
    if (!env) continue;
    if (env->has_reply() && env->request_id() == request_id) return env->reply();
    if (env->has_error() && env->error().fatal()) throw ServerError(env->error());
    kept.push_back(std::move(*env));
  }
}

bool Client::isOpen() const {
  return impl_->socket.is_open();
}

void Client::close() {
  boost::system::error_code ec;
  impl_->socket.shutdown(tcp::socket::shutdown_both, ec);
  impl_->socket.close(ec);
}

}  // namespace fetchworld
