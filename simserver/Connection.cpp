#include "simserver/Connection.h"

#include "common/Log.h"
#include "common/Version.h"

namespace asio = boost::asio;

namespace fetchworld::sim {

Connection::Connection(asio::ip::tcp::socket socket, std::uint64_t id, ConnectionLimits limits,
                       EnvelopeHandler on_envelope, ClosedHandler on_closed)
    : socket_(std::move(socket)),
      id_(id),
      limits_(limits),
      on_envelope_(std::move(on_envelope)),
      on_closed_(std::move(on_closed)),
      decoder_(limits.max_frame_bytes) {}

void Connection::start() {
  boost::system::error_code ec;
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  readMore();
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
        wire::Envelope envelope;
        while (true) {
          const auto status = self->decoder_.next(envelope);
          if (status == FrameDecoder::Status::kNeedMore) break;
          if (status != FrameDecoder::Status::kFrame) {
            wire::Error error;
            error.set_code(status == FrameDecoder::Status::kTooLarge ? wire::ERROR_FRAME_TOO_LARGE
                                                                     : wire::ERROR_BAD_FRAME);
            error.set_message(self->decoder_.error());
            FW_LOG(kWarn, "connection")
                << "client " << self->id_ << ": " << error.message() << "; closing its connection";
            self->sendFatal(error);
            return;
          }
          self->on_envelope_(self->id_, std::move(envelope));
          envelope = wire::Envelope();
        }
        self->readMore();
      });
}

void Connection::send(std::shared_ptr<const std::string> frame, bool is_percept) {
  if (closed_ || closing_) return;
  if (is_percept) {
    // Keep at most max_queued_percepts waiting; the one being written stays.
    std::size_t waiting = 0;
    for (std::size_t i = in_flight_; i < queue_.size(); ++i) waiting += queue_[i].is_percept;
    for (std::size_t i = in_flight_; waiting >= limits_.max_queued_percepts && i < queue_.size();) {
      if (queue_[i].is_percept) {
        queued_bytes_ -= queue_[i].frame->size();
        queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(i));
        --waiting;
        counters_->percepts_dropped.fetch_add(1, std::memory_order_relaxed);
      } else {
        ++i;
      }
    }
  }
  if (queued_bytes_ + frame->size() > limits_.max_queued_bytes) {
    wire::Error error;
    error.set_code(wire::ERROR_SEND_QUEUE_FULL);
    error.set_message("client reads too slowly: " + std::to_string(queued_bytes_) +
                      " bytes are waiting to be sent");
    FW_LOG(kWarn, "connection") << "client " << id_ << ": " << error.message() << "; closing";
    sendFatal(error);
    return;
  }
  queued_bytes_ += frame->size();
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
  for (const auto& item : queue_) queued_bytes_ += item.frame->size();
  closing_ = true;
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
                        self->queued_bytes_ -= self->queue_.front().frame->size();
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
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  queue_.clear();
  queued_bytes_ = 0;
  on_closed_(id_);
}

}  // namespace fetchworld::sim
