#pragma once
// A blocking client for simserver: connect, Hello, send commands, receive
// envelopes with a timeout. One thread uses one Client.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "fetchworld.pb.h"

namespace fetchworld {

class ClientError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The server refused the Hello or closed the connection with an Error.
class ServerError : public ClientError {
 public:
  explicit ServerError(const wire::Error& error)
      : ClientError(wire::ErrorCode_Name(error.code()) + ": " + error.message()), error_(error) {}
  const wire::Error& error() const { return error_; }

 private:
  wire::Error error_;
};

class Client {
 public:
  using Duration = std::chrono::milliseconds;

  Client();
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  void connect(const std::string& host, std::uint16_t port, Duration timeout = Duration(5000));

  // Sends Hello and waits for Welcome; throws ServerError on a refusal.
  wire::Welcome hello(wire::Role role, const std::string& name,
                      const wire::HelloOptions& options = {}, Duration timeout = Duration(5000));

  // Sends a command; returns its request id, which the reply and any action
  // status will carry.
  std::uint64_t send(const wire::Command& command);
  void sendEnvelope(const wire::Envelope& envelope);
  // Raw bytes, for tests of the server's handling of bad input.
  void sendRaw(const std::string& bytes);

  // The next envelope, or nothing when the timeout passes first. Throws
  // ClientError when the connection closes or sends an undecodable frame.
  std::optional<wire::Envelope> receive(Duration timeout);

  // Receives until the reply to `request_id`, keeping other envelopes for
  // later receive() calls.
  wire::CommandReply awaitReply(std::uint64_t request_id, Duration timeout = Duration(5000));

  bool isOpen() const;
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fetchworld
