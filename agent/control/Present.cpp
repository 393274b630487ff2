#include "agent/control/Present.h"

#include <algorithm>

namespace fetchworld::agent {
namespace {

bool named(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

Present::Present(const AtomSpace& space, const EventStore& events, const MinerOptions& miner,
                 double instant_memory)
    : space_(space), events_(events), miner_(miner), instant_memory_(instant_memory) {}

void Present::setOutcomes(Handle goal, Handle avoid) {
  goal_ = goal;
  avoid_ = avoid;
}

bool Present::isContextPredicate(Handle atom) const {
  const auto& outgoing = space_.outgoing(atom);
  if (outgoing.empty()) return false;
  return miner_.antecedents.empty() || named(miner_.antecedents, space_.name(outgoing.front()));
}

bool Present::isCue(Handle atom) const {
  if (!isContextPredicate(atom)) return false;
  const std::string& predicate = space_.name(space_.outgoing(atom).front());
  return !named(miner_.targets, predicate) && !named(miner_.actions, predicate);
}

bool Present::recentInstant(const Event& e, double now) const {
  // A word heard a moment ago is still the context of what to do now.
  if (e.open || e.start != e.end || now - e.start > instant_memory_) return false;
  if (e.atom == goal_ || e.atom == avoid_) return false;
  return isContextPredicate(e.atom);
}

std::vector<Handle> Present::tryContext(double now, const std::string& action_predicate) const {
  std::vector<Handle> context;
  for (const Event& e : events_.events()) {
    if (!(e.open || recentInstant(e, now)) || !isContextPredicate(e.atom)) continue;
    if (space_.name(space_.outgoing(e.atom).front()) != action_predicate) {
      context.push_back(e.atom);
    }
  }
  return context;
}

std::vector<Handle> Present::given(const std::vector<Handle>& facts) const {
  std::vector<Handle> out;
  for (Handle f : facts) {
    const std::string& predicate = space_.name(space_.outgoing(f).front());
    if (isContextPredicate(f) && !named(miner_.targets, predicate)) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace fetchworld::agent
