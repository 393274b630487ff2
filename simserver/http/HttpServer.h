#pragma once
// simserver's HTTP side (simserver --http PORT): the viewer's page and
// three.js from its installed folder, and WebSocket clients at /ws, which
// are clients of the simulation like any TCP one (WebSocketLink). On the
// server's I/O thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/Asio.h"

#include "simserver/net/ClientLink.h"
#include "simserver/net/ConnectionCounters.h"

namespace fetchworld::sim {

struct HttpOptions {
  std::string bind;        // the Server sets it: ServerOptions::bind, for both sides
  std::uint16_t port = 0;  // 0 picks a free port; HttpServer::port() tells which
  std::string viewer_dir;  // the page's folder; empty: the installed one (dataFile("viewer"))
  std::string three_dir = "/usr/share/javascript/three";  // Debian's libjs-three
  std::size_t max_sessions = 64;  // HTTP connections at once, not counting WebSocket clients
  double idle_timeout = 30;       // seconds an HTTP connection may wait for its next request
};

// How the HTTP side hands a new WebSocket client to the server.
struct LinkHub {
  std::function<std::uint64_t()> next_id;
  // Registers the link with the simulation, or sends it ERROR_NO_SLOT when
  // the server is full.
  std::function<void(std::uint64_t id, std::shared_ptr<ClientLink> link)> admit;
  std::function<void(std::uint64_t id, wire::Envelope&&)> received;
  std::function<void(std::uint64_t id)> closed;
};

struct HttpHost;  // HttpServer.cpp's state, shared with its sessions

class HttpServer {
 public:
  // Binds and listens; throws std::runtime_error when it cannot.
  HttpServer(boost::asio::io_context& io, HttpOptions options, ConnectionLimits limits,
             LinkHub hub);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const;
  void start();
  // Closes the acceptor and every HTTP connection (WebSocket links are the server's).
  void stop();

 private:
  std::shared_ptr<HttpHost> impl_;
};

}  // namespace fetchworld::sim
