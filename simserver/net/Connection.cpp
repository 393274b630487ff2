#include "simserver/net/Connection.h"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <algorithm>

#include "common/Log.h"
#include "common/Version.h"
#include "simserver/net/PerceptConflation.h"

namespace asio = boost::asio;

namespace fetchworld::sim {

namespace {
using Clock = std::chrono::steady_clock;

// Half-open connections (a peer that vanished without a FIN) end through TCP
// keepalive: probes after 30 s idle, every 10 s, 3 unanswered ones close it.
void keepAlive(asio::ip::tcp::socket& socket) {
  boost::system::error_code ec;
  socket.set_option(asio::socket_base::keep_alive(true), ec);
  const int fd = socket.native_handle();
  const int idle = 30, interval = 10, count = 3;
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPIDLE, &idle, sizeof idle);
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPINTVL, &interval, sizeof interval);
  ::setsockopt(fd, IPPROTO_TCP, TCP_KEEPCNT, &count, sizeof count);
}

// What a queued frame holds of memory: its bytes and its bookkeeping (a
// client that never reads its replies queues many small frames).
constexpr std::size_t kFrameOverhead = 128;
std::size_t cost(const std::string& frame) {
  return frame.size() + kFrameOverhead;
}

wire::Error limitError(wire::ErrorCode code, const std::string& message) {
  wire::Error e;
  e.set_code(code);
  e.set_message(message);
  return e;
}
}  // namespace

Connection::Connection(asio::ip::tcp::socket socket, std::uint64_t id, ConnectionLimits limits,
                       std::shared_ptr<FrameBudget> budget, EnvelopeHandler on_envelope,
                       ClosedHandler on_closed)
    : socket_(std::move(socket)),
      id_(id),
      limits_(limits),
      on_envelope_(std::move(on_envelope)),
      on_closed_(std::move(on_closed)),
      decoder_(limits.max_small_frame_bytes),
      budget_(std::move(budget)),
      pause_(socket_.get_executor()),
      watchdog_(socket_.get_executor()) {}

void Connection::start() {
  boost::system::error_code ec;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  keepAlive(socket_);
  started_ = refilled_ = Clock::now();
  tokens_ = limits_.max_envelopes_per_second;
  watch();
  readMore();
}

void Connection::watch() {
  watchdog_.expires_after(std::chrono::seconds(1));
  watchdog_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (ec || self->closed_) return;
    const auto now = Clock::now();
    const auto seconds = [&](Clock::time_point since) {
      return std::chrono::duration<double>(now - since).count();
    };
    if (self->closing_) {
      // A client that does not read even its Error is not waited for long.
      if (seconds(self->closing_since_) > 5.0) {
        self->close();
      } else {
        self->watch();
      }
      return;
    }
    if (!self->greeted_ && seconds(self->started_) > self->limits_.hello_timeout) {
      self->sendFatal(limitError(
          wire::ERROR_TIMEOUT,
          "no Hello within " + std::to_string(self->limits_.hello_timeout) + " s of connecting"));
      return;
    }
    // Bytes that have made no whole frame for a while (and not because the
    // connection waits for the simulation).
    if (!self->paused_ && self->decoder_.buffered() > 0 &&
        seconds(self->partial_since_) > self->limits_.frame_timeout) {
      self->sendFatal(limitError(wire::ERROR_TIMEOUT,
                                 "a frame begun " + std::to_string(self->limits_.frame_timeout) +
                                     " s ago is still not whole"));
      return;
    }
    self->watch();
  });
}

void Connection::account() {
  const std::size_t now = decoder_.buffered();
  if (now > 0 && accounted_ == 0) partial_since_ = Clock::now();
  if (now >= accounted_) {
    budget_->held.fetch_add(now - accounted_, std::memory_order_relaxed);
  } else {
    budget_->held.fetch_sub(accounted_ - now, std::memory_order_relaxed);
  }
  accounted_ = now;
}

void Connection::readMore() {
  if (closing_ || closed_) return;
  socket_.async_read_some(
      asio::buffer(buffer_),
      [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
        if (self->closed_ || self->closing_) return;
        if (ec) {
          if (ec != asio::error::eof && ec != asio::error::operation_aborted) {
            FW_LOG(kDebug, "connection") << "client " << self->id_ << " read: " << ec.message();
          }
          self->close();
          return;
        }
        self->decoder_.feed({self->buffer_.data(), n});
        self->account();
        if (self->budget_->held.load(std::memory_order_relaxed) > self->budget_->limit) {
          FW_LOG(kWarn, "connection")
              << "client " << self->id_ << ": the budget for unfinished frames is spent; closing";
          self->sendFatal(
              limitError(wire::ERROR_OVER_BUDGET,
                         "the server holds " + std::to_string(self->budget_->limit) +
                             " bytes of unfinished frames at most, from all clients together"));
          return;
        }
        self->drain();
      });
}

void Connection::drain() {
  paused_ = false;
  wire::Envelope envelope;
  while (!closed_ && !closing_) {
    // Within limits? Otherwise look again in a moment: the bytes wait in the decoder.
    const auto now = Clock::now();
    const bool controller = counters_->controller.load(std::memory_order_relaxed);
    const double rate =
        controller ? limits_.max_controller_envelopes_per_second : limits_.max_envelopes_per_second;
    decoder_.setMaxFrameBytes(controller ? limits_.max_frame_bytes : limits_.max_small_frame_bytes);
    tokens_ =
        std::min(rate, tokens_ + std::chrono::duration<double>(now - refilled_).count() * rate);
    refilled_ = now;
    const bool backlog = counters_->pending.load(std::memory_order_acquire) >= limits_.max_pending;
    if (tokens_ < 1 || backlog) {
      paused_ = true;
      // Wake when the next token is due, not sooner: a flood then costs a
      // wake-up per envelope it may send, not one every few milliseconds.
      const double wait = backlog ? 0.002 : std::max(0.002, (1 - tokens_) / rate);
      pause_.expires_after(
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait)));
      pause_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
        if (!ec && !self->closed_ && !self->closing_) self->drain();
      });
      return;
    }
    const auto status = decoder_.next(envelope);
    if (status == FrameDecoder::Status::kNeedMore) break;
    if (status != FrameDecoder::Status::kFrame) {
      const wire::Error error =
          limitError(status == FrameDecoder::Status::kTooLarge ? wire::ERROR_FRAME_TOO_LARGE
                                                               : wire::ERROR_BAD_FRAME,
                     decoder_.error());
      FW_LOG(kWarn, "connection") << "client " << id_ << ": " << error.message()
                                  << "; closing its connection";
      sendFatal(error);
      return;
    }
    // Only a Hello greets: a client sending anything else first holds its slot
    // no longer than --hello-timeout.
    if (envelope.has_hello()) greeted_ = true;
    partial_since_ = now;  // progress: what is left is a new frame's beginning
    tokens_ -= 1;
    account();
    counters_->pending.fetch_add(1, std::memory_order_acq_rel);
    on_envelope_(id_, std::move(envelope));
    envelope = wire::Envelope();
  }
  account();
  readMore();
}

void Connection::send(std::shared_ptr<const std::string> frame, bool is_percept) {
  if (closed_ || closing_) return;
  if (is_percept) {
    // Keep at most max_queued_percepts waiting; the one being written stays.
    // What happened in a dropped one goes out with the next.
    std::size_t waiting = 0;
    for (std::size_t i = in_flight_; i < queue_.size(); ++i) waiting += queue_[i].is_percept;
    for (std::size_t i = in_flight_; waiting >= limits_.max_queued_percepts && i < queue_.size();) {
      if (queue_[i].is_percept) {
        const std::ptrdiff_t freed = dropPercept(queue_, i, frame);
        queued_bytes_ =
            static_cast<std::size_t>(static_cast<std::ptrdiff_t>(queued_bytes_) - freed) -
            kFrameOverhead;
        --waiting;
        counters_->percepts_dropped.fetch_add(1, std::memory_order_relaxed);
      } else {
        ++i;
      }
    }
  }
  if (queued_bytes_ + cost(*frame) > limits_.max_queued_bytes) {
    wire::Error error;
    error.set_code(wire::ERROR_SEND_QUEUE_FULL);
    error.set_message("client reads too slowly: " + std::to_string(queued_bytes_) +
                      " bytes are waiting to be sent");
    FW_LOG(kWarn, "connection") << "client " << id_ << ": " << error.message() << "; closing";
    sendFatal(error);
    return;
  }
  queued_bytes_ += cost(*frame);
  queue_.push_back({std::move(frame), is_percept});
  if (in_flight_ == 0) writeNext();
}

void Connection::sendFatal(const wire::Error& error) {
  if (closed_ || closing_) return;
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  *envelope.mutable_error() = error;
  envelope.mutable_error()->set_fatal(true);
  // Whatever was waiting is dropped: only the Error still needs to reach the client.
  queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(in_flight_), queue_.end());
  queue_.push_back({std::make_shared<const std::string>(encodeFrame(envelope)), false});
  queued_bytes_ = 0;
  for (const auto& item : queue_) queued_bytes_ += cost(*item.frame);
  closing_ = true;
  closing_since_ = Clock::now();
  // Nothing more is read: what it held of unfinished frames is free at once.
  budget_->held.fetch_sub(accounted_, std::memory_order_relaxed);
  accounted_ = 0;
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_receive, ec);
  if (in_flight_ == 0) writeNext();
}

void Connection::writeNext() {
  if (closed_) return;
  if (queue_.empty()) {
    if (closing_) close();
    return;
  }
  // Everything queued goes out in one gathered write: a reply and the
  // percept that follows it cost one system call and one wake-up.
  std::vector<asio::const_buffer> buffers;
  std::vector<std::shared_ptr<const std::string>> frames;  // alive until the write ends
  in_flight_ = std::min(queue_.size(), kMaxGather);
  buffers.reserve(in_flight_);
  for (std::size_t i = 0; i < in_flight_; ++i) {
    buffers.push_back(asio::buffer(*queue_[i].frame));
    frames.push_back(queue_[i].frame);
  }
  asio::async_write(socket_, buffers,
                    [self = shared_from_this(), frames = std::move(frames)](
                        const boost::system::error_code& ec, std::size_t n) {
                      if (self->closed_) return;
                      self->counters_->bytes_sent.fetch_add(n, std::memory_order_relaxed);
                      for (std::size_t i = 0; i < self->in_flight_; ++i) {
                        self->queued_bytes_ -= cost(*self->queue_.front().frame);
                        self->queue_.pop_front();
                      }
                      self->in_flight_ = 0;
                      if (ec) {
                        self->close();
                        return;
                      }
                      self->writeNext();
                    });
}

void Connection::close() {
  if (closed_) return;
  closed_ = true;
  pause_.cancel();
  watchdog_.cancel();
  budget_->held.fetch_sub(accounted_, std::memory_order_relaxed);
  accounted_ = 0;
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  queue_.clear();
  queued_bytes_ = 0;
  on_closed_(id_);
}

}  // namespace fetchworld::sim
