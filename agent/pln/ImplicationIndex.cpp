#include "agent/pln/ImplicationIndex.h"

namespace fetchworld::agent::pln {

std::size_t ImplicationIndex::SequenceHash::operator()(std::span<const Handle> v) const noexcept {
  std::size_t h = v.size();
  for (Handle x : v) h = h * 0x9e3779b97f4a7c15ull + x.index();
  return h;
}

ImplicationIndex::ByConsequent& ImplicationIndex::read(Handle consequent) {
  ByConsequent& entry = by_consequent_[consequent];
  const auto& incoming = space_.incoming(consequent);
  for (; entry.read < incoming.size(); ++entry.read) {
    const Handle s = incoming[entry.read];
    if (!isImplication(space_.type(s)) || space_.outgoing(s, 1) != consequent) continue;
    entry.to.push_back(s);
    const Handle sa = space_.outgoing(s, 0);
    if (space_.type(sa) != AtomType::kSequentialAndLink) continue;
    const auto& more = space_.outgoing(sa);
    if (more.size() < 2) continue;
    for (std::size_t e = 0; e < more.size(); ++e) {
      std::vector<Handle> less;
      less.reserve(more.size() - 1);
      for (std::size_t k = 0; k < more.size(); ++k) {
        if (k != e) less.push_back(more[k]);
      }
      auto& list = entry.index[std::move(less)];
      // A repeated condition gives the same shorter sequence twice: one entry.
      if (list.empty() || list.back().implication != s) list.push_back({s, more[e]});
    }
  }
  return entry;
}

}  // namespace fetchworld::agent::pln
