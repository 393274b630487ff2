#include "FrameProxy.h"

#include <sys/socket.h>

#include "common/Framing.h"

namespace fetchworld::test {

namespace asio = boost::asio;
using asio::ip::tcp;

FrameProxy::FrameProxy(std::uint16_t server_port, Up up, Down down)
    : up_(std::move(up)),
      down_(std::move(down)),
      acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)),
      client_(io_),
      server_(io_) {
  port_ = acceptor_.local_endpoint().port();
  thread_ = std::thread([this, server_port] { serve(server_port); });
}

FrameProxy::~FrameProxy() {
  stopping_ = true;
  {
    std::lock_guard<std::mutex> lock(sockets_);
    // Unblocks the accept and both reads.
    ::shutdown(acceptor_.native_handle(), SHUT_RDWR);
    if (client_.is_open()) ::shutdown(client_.native_handle(), SHUT_RDWR);
    if (server_.is_open()) ::shutdown(server_.native_handle(), SHUT_RDWR);
  }
  thread_.join();
}

void FrameProxy::serve(std::uint16_t server_port) {
  boost::system::error_code ec;
  tcp::socket accepted(io_);
  acceptor_.accept(accepted, ec);
  if (ec || stopping_) return;
  {
    std::lock_guard<std::mutex> lock(sockets_);
    client_ = std::move(accepted);
    server_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), server_port), ec);
  }
  if (ec) return;
  std::thread up([this] { forward(client_, server_, false); });
  forward(server_, client_, true);
  {
    std::lock_guard<std::mutex> lock(sockets_);
    ::shutdown(client_.native_handle(), SHUT_RDWR);
    ::shutdown(server_.native_handle(), SHUT_RDWR);
  }
  up.join();
}

void FrameProxy::forward(tcp::socket& from, tcp::socket& to, bool down) {
  // Plain system calls on the two descriptors: one thread reads a socket that
  // the other writes, which Asio's socket objects do not promise to allow.
  const int in = from.native_handle(), out = to.native_handle();
  FrameDecoder decoder;
  std::array<char, 64 * 1024> buffer{};
  while (!stopping_) {
    const ssize_t n = ::recv(in, buffer.data(), buffer.size(), 0);
    if (n <= 0) break;
    decoder.feed(std::string_view(buffer.data(), static_cast<std::size_t>(n)));
    wire::Envelope envelope;
    FrameDecoder::Status status;
    while ((status = decoder.next(envelope)) == FrameDecoder::Status::kFrame) {
      if (down) {
        down_(envelope);
      } else {
        up_(envelope);
      }
      const std::string frame = encodeFrame(envelope);
      for (std::size_t sent = 0; sent < frame.size();) {
        const ssize_t k = ::send(out, frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
        if (k <= 0) return;
        sent += static_cast<std::size_t>(k);
      }
      envelope.Clear();
    }
    if (status != FrameDecoder::Status::kNeedMore) return;
  }
}

}  // namespace fetchworld::test
