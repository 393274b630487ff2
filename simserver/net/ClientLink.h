#pragma once
// What the server needs of one client's connection, whatever carries it: a
// TCP socket with length-prefixed frames (Connection) or a browser's
// WebSocket with JSON text (WebSocketLink). Called on the I/O thread only.

#include <cstdint>
#include <memory>
#include <string>

#include "fetchworld.pb.h"
#include "simserver/net/ConnectionCounters.h"

namespace fetchworld::sim {

class ClientLink {
 public:
  virtual ~ClientLink() = default;
  // Queues an encoded frame (encodeFrame). A percept may be dropped in favour of a newer one.
  virtual void send(std::shared_ptr<const std::string> frame, bool is_percept) = 0;
  // Sends an Error and closes once it is written; reads stop at once.
  virtual void sendFatal(const wire::Error& error) = 0;
  virtual void close() = 0;
  virtual const std::shared_ptr<ConnectionCounters>& counters() const = 0;
};

}  // namespace fetchworld::sim
