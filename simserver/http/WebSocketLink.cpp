#include "simserver/http/WebSocketLink.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>

#include "common/Framing.h"
#include "common/Log.h"
#include "common/Version.h"
#include "simserver/net/PerceptConflation.h"

namespace fetchworld::sim {
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using Clock = std::chrono::steady_clock;

namespace {
wire::Error makeError(wire::ErrorCode code, const std::string& message) {
  wire::Error e;
  e.set_code(code);
  e.set_message(message);
  return e;
}
}  // namespace

WebSocketLink::WebSocketLink(beast::tcp_stream stream, std::uint64_t id, ConnectionLimits limits,
                             EnvelopeHandler on_envelope, ClosedHandler on_closed)
    : ws_(std::move(stream)),
      id_(id),
      limits_(limits),
      on_envelope_(std::move(on_envelope)),
      on_closed_(std::move(on_closed)),
      pause_(ws_.get_executor()),
      pace_(ws_.get_executor()),
      hello_deadline_(ws_.get_executor()) {}

void WebSocketLink::start(Request request) {
  beast::get_lowest_layer(ws_).expires_never();
  // Pings an idle peer and closes one that stops answering: no half-open links.
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(limits_.max_small_frame_bytes);
  refilled_ = Clock::now();
  tokens_ = limits_.max_envelopes_per_second;
  ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
    if (self->closed_) return;
    if (ec) {
      FW_LOG(kDebug, "websocket") << "client " << self->id_ << " handshake: " << ec.message();
      self->close();
      return;
    }
    self->open_ = true;
    self->hello_deadline_.expires_after(std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(self->limits_.hello_timeout)));
    self->hello_deadline_.async_wait([self](const boost::system::error_code& e) {
      if (e || self->greeted_ || self->closed_) return;
      self->sendFatal(makeError(
          wire::ERROR_TIMEOUT,
          "no Hello within " + std::to_string(self->limits_.hello_timeout) + " s of connecting"));
    });
    self->readNext();
    self->writeNext();
  });
}

void WebSocketLink::readNext() {
  if (closing_ || closed_) return;
  const bool controller = counters_->controller.load(std::memory_order_relaxed);
  const double rate =
      controller ? limits_.max_controller_envelopes_per_second : limits_.max_envelopes_per_second;
  const auto now = Clock::now();
  tokens_ = std::min(rate, tokens_ + std::chrono::duration<double>(now - refilled_).count() * rate);
  refilled_ = now;
  const bool backlog = counters_->pending.load(std::memory_order_acquire) >= limits_.max_pending;
  if (tokens_ < 1 || backlog) {
    // Read later: the browser's messages wait in TCP, as a fast TCP client's do.
    const double wait = backlog ? 0.002 : std::max(0.002, (1 - tokens_) / rate);
    pause_.expires_after(
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait)));
    pause_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (!ec) self->readNext();
    });
    return;
  }
  ws_.read_message_max(controller ? limits_.max_frame_bytes : limits_.max_small_frame_bytes);
  ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (self->closed_ || self->closing_) return;
    if (ec) {
      if (ec != websocket::error::closed) {
        FW_LOG(kDebug, "websocket") << "client " << self->id_ << " read: " << ec.message();
      }
      self->close();
      return;
    }
    const std::string message = beast::buffers_to_string(self->in_.data());
    self->in_.consume(self->in_.size());
    self->tokens_ -= 1;
    self->received(message, !self->ws_.got_text());
    self->readNext();
  });
}

void WebSocketLink::received(const std::string& message, bool binary) {
  wire::Envelope envelope;
  bool ok = false;
  std::string why;
  if (binary) {
    ok = envelope.ParseFromString(message);
    why = "a binary message must be one serialized Envelope";
  } else {
    google::protobuf::util::JsonParseOptions options;
    const auto status = google::protobuf::util::JsonStringToMessage(message, &envelope, options);
    ok = status.ok();
    why = "not an Envelope in protobuf's JSON mapping: " + status.ToString();
  }
  if (!ok) {
    FW_LOG(kWarn, "websocket") << "client " << id_ << ": " << why << "; closing";
    sendFatal(makeError(wire::ERROR_BAD_FRAME, why));
    return;
  }
  if (envelope.has_hello()) greeted_ = true;  // anything else first does not hold the slot
  counters_->pending.fetch_add(1, std::memory_order_acq_rel);
  on_envelope_(id_, std::move(envelope));
}

void WebSocketLink::send(std::shared_ptr<const std::string> frame, bool is_percept) {
  if (closed_ || closing_) return;
  if (is_percept) {
    // One percept waits at most: a slow page sees the newest view, and
    // every event of the ones it missed.
    for (std::size_t i = 0; i < queue_.size();) {
      if (queue_[i].is_percept) {
        dropPercept(queue_, i, frame);
        counters_->percepts_dropped.fetch_add(1, std::memory_order_relaxed);
      } else {
        ++i;
      }
    }
  }
  std::size_t queued = 0;
  for (const auto& item : queue_) queued += item.frame->size();
  if (queued + frame->size() > limits_.max_queued_bytes) {
    sendFatal(makeError(
        wire::ERROR_SEND_QUEUE_FULL,
        "client reads too slowly: " + std::to_string(queued) + " bytes are waiting to be sent"));
    return;
  }
  queue_.push_back({std::move(frame), is_percept});
  writeNext();
}

void WebSocketLink::sendFatal(const wire::Error& error) {
  if (closed_ || closing_) return;
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  *envelope.mutable_error() = error;
  envelope.mutable_error()->set_fatal(true);
  queue_.clear();
  queue_.push_back({std::make_shared<const std::string>(encodeFrame(envelope)), false});
  closing_ = true;
  pause_.cancel();
  writeNext();
}

void WebSocketLink::writeNext() {
  if (closed_ || !open_ || writing_) return;
  if (queue_.empty()) {
    if (closing_) {
      writing_ = true;
      ws_.async_close(websocket::close_code::policy_error,
                      [self = shared_from_this()](beast::error_code) { self->close(); });
    }
    return;
  }
  const auto now = Clock::now();
  const auto spacing = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / kMaxPerceptRate));
  if (queue_.front().is_percept && now - last_percept_ < spacing) {
    writing_ = true;  // until the pacing timer fires; a newer percept may replace this one
    pace_.expires_at(last_percept_ + spacing);
    pace_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      self->writing_ = false;
      if (!ec) self->writeNext();
    });
    return;
  }
  const Outgoing item = queue_.front();
  queue_.pop_front();
  if (item.is_percept) last_percept_ = now;
  wire::Envelope envelope;
  // The frame is the server's own encoding: its 4-byte prefix, then the Envelope.
  envelope.ParseFromArray(item.frame->data() + 4, static_cast<int>(item.frame->size() - 4));
  out_.clear();
  google::protobuf::util::JsonPrintOptions options;
  google::protobuf::util::MessageToJsonString(envelope, &out_, options);
  writing_ = true;
  ws_.text(true);
  ws_.async_write(asio::buffer(out_),
                  [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                    self->writing_ = false;
                    if (self->closed_) return;
                    self->counters_->bytes_sent.fetch_add(n, std::memory_order_relaxed);
                    if (ec) {
                      self->close();
                      return;
                    }
                    self->writeNext();
                  });
}

void WebSocketLink::close() {
  if (closed_) return;
  closed_ = true;
  pause_.cancel();
  pace_.cancel();
  hello_deadline_.cancel();
  beast::error_code ec;
  beast::get_lowest_layer(ws_).socket().shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  beast::get_lowest_layer(ws_).socket().close(ec);
  queue_.clear();
  on_closed_(id_);
}

}  // namespace fetchworld::sim
