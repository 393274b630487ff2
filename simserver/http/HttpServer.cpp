#include "simserver/http/HttpServer.h"

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <set>

#include "common/DataPaths.h"
#include "common/Log.h"
#include "simserver/http/StaticFiles.h"
#include "simserver/http/WebSocketLink.h"

namespace fetchworld::sim {
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using asio::ip::tcp;

namespace {
class HttpSession;
constexpr std::size_t kMaxHeaderBytes = 16 * 1024;
constexpr std::size_t kMaxRequestBytes = 2 * kMaxHeaderBytes;
}  // namespace

struct HttpHost : std::enable_shared_from_this<HttpHost> {
  asio::io_context& io;
  HttpOptions options;
  ConnectionLimits limits;
  LinkHub hub;
  StaticFiles files;
  tcp::acceptor acceptor{io};
  std::set<std::shared_ptr<HttpSession>> sessions;
  bool stopped = false;

  HttpHost(asio::io_context& context, HttpOptions o, ConnectionLimits l, LinkHub h)
      : io(context),
        options(std::move(o)),
        limits(l),
        hub(std::move(h)),
        files({{"/", options.viewer_dir.empty() ? dataFile("viewer") : options.viewer_dir},
               {"/three/", options.three_dir}}) {}

  void accept();
  void evictStalest();
};

namespace {
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, std::shared_ptr<HttpHost> server)
      : stream_(std::move(socket)), server_(std::move(server)) {}

  void start() { read(); }

  // Waiting for a request (or the rest of one) since `since()`.
  bool waiting() const { return waiting_; }
  std::chrono::steady_clock::time_point since() const { return since_; }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.socket().close(ec);
  }

 private:
  void read() {
    waiting_ = true;
    since_ = std::chrono::steady_clock::now();
    parser_.emplace();
    parser_->header_limit(kMaxHeaderBytes);
    parser_->body_limit(kMaxHeaderBytes);
    stream_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(server_->options.idle_timeout)));
    parsed_ = 0;
    // A request already buffered behind the last one is parsed first.
    parse();
  }

  // A request is read from the socket and parsed here, its bytes counted:
  // Beast's header_limit does not count empty header lines ("X:"), and 4 MB
  // of them in one write were answered 200 while the server held 78 MB.
  void readSome() {
    // (A full buffer the parser cannot take from is over the limit too.)
    if (parsed_ > kMaxRequestBytes || buffer_.size() >= kMaxRequestBytes) {
      onRequest(http::error::header_limit);
      return;
    }
    stream_.async_read_some(buffer_.prepare(kMaxRequestBytes - buffer_.size()),
                            [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                              if (ec == asio::error::eof) ec = http::error::end_of_stream;
                              if (ec) {
                                self->onRequest(ec);
                                return;
                              }
                              self->buffer_.commit(n);
                              self->parsed_ += n;
                              self->parse();
                            });
  }

  void parse() {
    beast::error_code ec;
    while (buffer_.size() > 0 && !parser_->is_done()) {
      const std::size_t used = parser_->put(buffer_.data(), ec);
      buffer_.consume(used);
      if (ec == http::error::need_more) break;
      if (ec) {
        onRequest(ec);
        return;
      }
    }
    if (parser_->is_done()) {
      onRequest({});
    } else {
      readSome();
    }
  }

  void finish() {
    close();
    server_->sessions.erase(shared_from_this());
  }

  void onRequest(beast::error_code ec) {
    waiting_ = false;
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == asio::error::operation_aborted || ec == asio::error::connection_reset) {
      finish();
      return;
    }
    if (ec) {
      // Malformed HTTP: this connection only gets a 400 and is closed.
      FW_LOG(kDebug, "http") << "bad request: " << ec.message();
      respond(http::status::bad_request, "bad request: " + ec.message() + "\n", false);
      return;
    }
    http::request<http::empty_body> request = parser_->release();
    const std::string target(request.target());
    if (beast::websocket::is_upgrade(request)) {
      if (target.substr(0, target.find('?')) != "/ws") {
        respond(http::status::not_found, "WebSocket clients connect at /ws\n", false);
        return;
      }
      upgrade(std::move(request));
      return;
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      respond(http::status::method_not_allowed, "only GET and HEAD\n", request.keep_alive());
      return;
    }
    const auto found = server_->files.resolve(target);
    if (const auto* refusal = std::get_if<StaticFiles::Refusal>(&found)) {
      if (*refusal == StaticFiles::Refusal::kForbidden) {
        respond(http::status::forbidden, "forbidden: " + target + "\n", request.keep_alive());
      } else {
        respond(http::status::not_found, "not found: " + target + "\n", request.keep_alive());
      }
      return;
    }
    const auto& file = std::get<StaticFiles::Found>(found);
    http::file_body::value_type body;
    body.open(file.path.c_str(), beast::file_mode::scan, ec);
    if (ec) {
      respond(http::status::not_found, "not found: " + target + "\n", request.keep_alive());
      return;
    }
    auto response = std::make_shared<http::response<http::file_body>>(
        std::piecewise_construct, std::make_tuple(std::move(body)),
        std::make_tuple(http::status::ok, request.version()));
    response->set(http::field::content_type, file.content_type);
    response->set(http::field::cache_control, "no-cache");
    response->keep_alive(request.keep_alive());
    response->prepare_payload();
    const bool head = request.method() == http::verb::head;
    if (head) {
      auto header = std::make_shared<http::response_serializer<http::file_body>>(*response);
      http::async_write_header(
          stream_, *header,
          [self = shared_from_this(), response, header](beast::error_code e, std::size_t) {
            self->written(e, *response);
          });
      return;
    }
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code e, std::size_t) {
                        self->written(e, *response);
                      });
  }

  template <class Response>
  void written(beast::error_code ec, const Response& response) {
    if (ec || !response.keep_alive() || server_->stopped) {
      finish();
      return;
    }
    read();
  }

  void respond(http::status status, const std::string& text, bool keep_alive) {
    auto response = std::make_shared<http::response<http::string_body>>(status, 11);
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->body() = text;
    response->keep_alive(keep_alive);
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code e, std::size_t) {
                        self->written(e, *response);
                      });
  }

  void upgrade(http::request<http::empty_body> request) {
    const std::uint64_t id = server_->hub.next_id();
    auto link = std::make_shared<WebSocketLink>(std::move(stream_), id, server_->limits,
                                                server_->hub.received, server_->hub.closed);
    server_->sessions.erase(shared_from_this());
    server_->hub.admit(id, link);
    link->start(std::move(request));
  }

  beast::tcp_stream stream_;
  bool waiting_ = false;
  std::chrono::steady_clock::time_point since_;
  beast::flat_buffer buffer_{kMaxRequestBytes};
  std::size_t parsed_ = 0;  // bytes of the request being read
  std::optional<http::request_parser<http::empty_body>> parser_;
  std::shared_ptr<HttpHost> server_;
};
}  // namespace

void HttpHost::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (ec != asio::error::operation_aborted && !self->stopped) {
        FW_LOG(kWarn, "http") << "accept: " << ec.message();
        self->accept();
      }
      return;
    }
    // Full: the connection that has waited longest for its request makes room.
    // A crowd that sends half a request and holds on cannot keep the page
    // from a viewer, whose requests come whole at once.
    if (self->sessions.size() >= self->options.max_sessions) self->evictStalest();
    if (self->sessions.size() >= self->options.max_sessions) {
      // Refused at once: a crowd of busy HTTP connections cannot grow without bound.
      beast::error_code ignored;
      socket.close(ignored);
    } else {
      auto session = std::make_shared<HttpSession>(std::move(socket), self);
      self->sessions.insert(session);
      session->start();
    }
    self->accept();
  });
}

void HttpHost::evictStalest() {
  std::shared_ptr<HttpSession> stalest;
  for (const auto& s : sessions) {
    if (s->waiting() && (!stalest || s->since() < stalest->since())) stalest = s;
  }
  if (!stalest) return;
  FW_LOG(kDebug, "http") << "full: closing the connection that waited longest for a request";
  stalest->close();
  sessions.erase(stalest);
}

HttpServer::HttpServer(asio::io_context& io, HttpOptions options, ConnectionLimits limits,
                       LinkHub hub)
    : impl_(std::make_shared<HttpHost>(io, std::move(options), limits, std::move(hub))) {
  HttpHost& m = *impl_;
  beast::error_code ec;
  const auto address = asio::ip::make_address(m.options.bind, ec);
  if (ec) throw std::runtime_error("bad --bind address '" + m.options.bind + "': " + ec.message());
  const tcp::endpoint endpoint(address, m.options.port);
  m.acceptor.open(endpoint.protocol(), ec);
  if (!ec) m.acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) m.acceptor.bind(endpoint, ec);
  if (!ec) m.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen for HTTP on " + m.options.bind + ":" +
                             std::to_string(m.options.port) + ": " + ec.message());
  }
}

HttpServer::~HttpServer() = default;

std::uint16_t HttpServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void HttpServer::start() {
  impl_->accept();
}

void HttpServer::stop() {
  HttpHost& m = *impl_;
  m.stopped = true;
  beast::error_code ec;
  m.acceptor.close(ec);
  for (const auto& session : std::set(m.sessions)) session->close();
  m.sessions.clear();
}

}  // namespace fetchworld::sim
