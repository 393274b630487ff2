#pragma once
// Teacher Hellos reach the simulation at a bounded rate, on the I/O thread:
// a wrong token is refused at once, so without a bound one process could try
// thousands a second. Up to `burst` pass at once, then `rate` a second, the
// rest held in order of arrival (each client's later envelopes behind its
// Hello): a guesser gets `rate` guesses a second however many connections it
// opens, and the real teacher waits at most --max-clients / rate seconds
// behind it, never locked out. Only where the teacher role needs a token.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <set>
#include <utility>

#include "common/Asio.h"
#include "fetchworld.pb.h"

namespace fetchworld::sim {

class HelloPacing {
 public:
  using Deliver = std::function<void(std::uint64_t client, wire::Envelope&&)>;
  HelloPacing(boost::asio::io_context& io, Deliver deliver, double rate = 10, double burst = 10);

  // An envelope from `client`: delivered now, or held behind what waits.
  void received(std::uint64_t client, wire::Envelope&& envelope);
  // What `client` had waiting is dropped.
  void closed(std::uint64_t client);

 private:
  using Clock = std::chrono::steady_clock;
  void refill();
  // Delivers what may go now; waits for the next allowance when a Hello is left.
  void serve();

  boost::asio::steady_timer timer_;
  Deliver deliver_;
  double rate_, burst_;
  double allowance_;
  Clock::time_point refilled_ = Clock::now();
  std::deque<std::pair<std::uint64_t, wire::Envelope>> waiting_;
  std::multiset<std::uint64_t> held_;  // clients with envelopes waiting, once per envelope
  bool timing_ = false;
  bool warned_ = false;
};

}  // namespace fetchworld::sim
