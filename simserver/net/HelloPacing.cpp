#include "simserver/net/HelloPacing.h"

#include <algorithm>

#include "common/Log.h"

namespace fetchworld::sim {

HelloPacing::HelloPacing(boost::asio::io_context& io, Deliver deliver, double rate, double burst)
    : timer_(io), deliver_(std::move(deliver)), rate_(rate), burst_(burst), allowance_(burst) {}

void HelloPacing::refill() {
  const auto now = Clock::now();
  allowance_ =
      std::min(burst_, allowance_ + rate_ * std::chrono::duration<double>(now - refilled_).count());
  refilled_ = now;
}

void HelloPacing::received(std::uint64_t client, wire::Envelope&& envelope) {
  const bool teacher_hello = envelope.has_hello() && envelope.hello().role() == wire::ROLE_TEACHER;
  if (!held_.count(client) && !teacher_hello) {
    deliver_(client, std::move(envelope));
    return;
  }
  held_.insert(client);
  waiting_.emplace_back(client, std::move(envelope));
  serve();
}

void HelloPacing::closed(std::uint64_t client) {
  if (!held_.count(client)) return;
  held_.erase(client);
  waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(),
                                [client](const auto& w) { return w.first == client; }),
                 waiting_.end());
}

void HelloPacing::serve() {
  refill();
  while (!waiting_.empty()) {
    auto& [client, envelope] = waiting_.front();
    const bool teacher_hello =
        envelope.has_hello() && envelope.hello().role() == wire::ROLE_TEACHER;
    if (teacher_hello && allowance_ < 1) break;
    if (teacher_hello) allowance_ -= 1;
    held_.erase(held_.find(client));
    const std::uint64_t id = client;
    wire::Envelope e = std::move(envelope);
    waiting_.pop_front();
    deliver_(id, std::move(e));
  }
  if (waiting_.empty()) {
    warned_ = false;
    return;
  }
  if (!warned_) {
    FW_LOG(kWarn, "server") << "teacher Hellos come faster than " << rate_
                            << " a second: the rest wait their turn";
    warned_ = true;
  }
  if (timing_) return;
  timing_ = true;
  timer_.expires_after(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>((1 - allowance_) / rate_)));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    timing_ = false;
    if (!ec) serve();
  });
}

}  // namespace fetchworld::sim
