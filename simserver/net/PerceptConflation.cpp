#include "simserver/net/PerceptConflation.h"

#include <cassert>

#include "common/Framing.h"
#include "fetchworld.pb.h"

namespace fetchworld::sim {
namespace {

constexpr std::size_t kLengthPrefix = 4;

wire::Envelope decodePerceptFrame(const std::string& frame) {
  wire::Envelope envelope;
  const bool parsed = frame.size() >= kLengthPrefix &&
                      envelope.ParseFromArray(frame.data() + kLengthPrefix,
                                              static_cast<int>(frame.size() - kLengthPrefix));
  // Only the server's own percept frames are queued as percepts.
  assert(parsed && envelope.has_percept());
  (void)parsed;
  return envelope;
}

// `older`'s items, then `newer`'s, in `newer`.
template <class Field>
void prepend(Field* newer, const Field& older) {
  if (older.empty()) return;
  Field all = older;
  all.MergeFrom(*newer);
  newer->Swap(&all);
}

}  // namespace

std::string conflatePercepts(const std::string& older, const std::string& newer) {
  const wire::Envelope o_envelope = decodePerceptFrame(older);
  wire::Envelope n_envelope = decodePerceptFrame(newer);
  const wire::Percept& o = o_envelope.percept();
  wire::Percept& n = *n_envelope.mutable_percept();
  prepend(n.mutable_heard(), o.heard());
  prepend(n.mutable_touch(), o.touch());
  prepend(n.mutable_rewards(), o.rewards());
  prepend(n.mutable_statuses(), o.statuses());
  prepend(n.mutable_events(), o.events());
  prepend(n.mutable_minds(), o.minds());
  n.set_episode_reset(n.episode_reset() || o.episode_reset());
  // (Of several resets merged, one that ended a timed-out episode says so.)
  n.set_episode_timed_out(n.episode_timed_out() || o.episode_timed_out());
  n.set_teaching_ended(n.teaching_ended() || o.teaching_ended());
  n.set_frames_conflated(n.frames_conflated() + 1 + o.frames_conflated());
  return encodeFrame(n_envelope);
}

}  // namespace fetchworld::sim
