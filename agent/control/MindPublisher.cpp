#include "agent/control/MindPublisher.h"

#include <algorithm>

#include "agent/control/MindReport.h"
#include "common/Version.h"

namespace fetchworld::agent {

void MindPublisher::frameTook(double ms) {
  if (recent_ms_.size() < kWindow) {
    recent_ms_.push_back(ms);
  } else {
    recent_ms_[next_++ % kWindow] = ms;
  }
}

void MindPublisher::maybePublish(const AgentMind& mind, Client& client) {
  if (rate_ <= 0) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  // The plan by its steps' ExecutionLinks (no text built every frame), and what remains.
  std::vector<Handle> plan;
  if (mind.following()) {
    for (const auto& step : mind.lastPlan().steps) plan.push_back(step.execution);
  }
  const std::size_t remaining = mind.plan().steps.size();
  const bool changed = plan != last_plan_ || remaining != last_remaining_;
  if (since < 1.0 / rate_ && !(changed && since >= 0.1)) return;
  wire::Envelope envelope;
  envelope.set_protocol_major(kProtocolMajor);
  *envelope.mutable_mind() = publicMind(mind);
  if (!recent_ms_.empty()) {
    std::vector<double> sorted = recent_ms_;
    std::sort(sorted.begin(), sorted.end());
    auto& counters = *envelope.mutable_mind()->mutable_counters();
    counters["frame_ms_median"] = sorted[sorted.size() / 2];
    counters["frame_ms_p99"] = sorted[std::min(sorted.size() - 1, sorted.size() * 99 / 100)];
  }
  client.sendEnvelope(envelope);
  last_ = now;
  last_plan_ = plan;
  last_remaining_ = remaining;
}

}  // namespace fetchworld::agent
