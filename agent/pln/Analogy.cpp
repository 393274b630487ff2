#include "agent/pln/Analogy.h"

#include <algorithm>
#include <map>

namespace fetchworld::agent::pln {
namespace {

// A partial one-to-one map of concepts, identities included (a concept kept
// as it is cannot also be another's image). A few entries: a vector.
class Matcher {
 public:
  explicit Matcher(const AtomSpace& space) : space_(space) {}

  bool match(Handle a, Handle b) {
    if (space_.type(a) != space_.type(b)) return false;
    if (space_.isNode(a))
      return a == b ? bind(a, b) : space_.type(a) == AtomType::kConceptNode && bind(a, b);
    const auto& x = space_.outgoing(a);
    const auto& y = space_.outgoing(b);
    if (x.size() != y.size()) return false;
    if (isUnordered(space_.type(a))) return matchAnyOrder(x, y, x.size());
    if (space_.type(a) == AtomType::kSequentialAndLink && x.size() > 2) {
      return match(x.back(), y.back()) && matchAnyOrder(x, y, x.size() - 1);
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!match(x[i], y[i])) return false;
    }
    return true;
  }

  Renaming renaming() const {
    Renaming out;
    for (const auto& [from, to] : pairs_) {
      if (from != to) out.emplace_back(from, to);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  bool bind(Handle a, Handle b) {
    for (const auto& [from, to] : pairs_) {
      if (from == a || to == b) return from == a && to == b;
    }
    pairs_.emplace_back(a, b);
    return true;
  }

  // The first n of x onto the first n of y, in any order (backtracking: n is a few).
  bool matchAnyOrder(const std::vector<Handle>& x, const std::vector<Handle>& y, std::size_t n) {
    std::vector<bool> used(n, false);
    return matchFrom(x, y, n, 0, used);
  }
  bool matchFrom(const std::vector<Handle>& x, const std::vector<Handle>& y, std::size_t n,
                 std::size_t i, std::vector<bool>& used) {
    if (i == n) return true;
    for (std::size_t j = 0; j < n; ++j) {
      if (used[j]) continue;
      const auto saved = pairs_;
      if (match(x[i], y[j])) {
        used[j] = true;
        if (matchFrom(x, y, n, i + 1, used)) return true;
        used[j] = false;
      }
      pairs_ = saved;
    }
    return false;
  }

  const AtomSpace& space_;
  std::vector<std::pair<Handle, Handle>> pairs_;
};

Handle imageOf(const Renaming& renaming, Handle h) {
  const auto it = std::lower_bound(renaming.begin(), renaming.end(), h,
                                   [](const auto& pair, Handle x) { return pair.first < x; });
  return it != renaming.end() && it->first == h ? it->second : Handle();
}

bool renamesAny(const AtomSpace& space, Handle h, const Renaming& renaming) {
  if (space.isNode(h)) return static_cast<bool>(imageOf(renaming, h));
  const auto& out = space.outgoing(h);
  return std::any_of(out.begin(), out.end(),
                     [&](Handle o) { return renamesAny(space, o, renaming); });
}

// A hash of `h` with its concepts left out, in which the elements that
// match in any order (Matcher) are taken in sorted order: atoms parallel
// under a renaming have the same shape.
std::uint64_t shapeOf(const AtomSpace& space, Handle h) {
  constexpr std::uint64_t kMix = 0x9e3779b97f4a7c15ull;
  const AtomType type = space.type(h);
  std::uint64_t out = static_cast<std::uint64_t>(type) + 1;
  if (space.isNode(h)) return type == AtomType::kConceptNode ? out : out * kMix + h.index() + 1;
  std::vector<std::uint64_t> parts;
  for (Handle o : space.outgoing(h)) parts.push_back(shapeOf(space, o));
  if (isUnordered(type)) {
    std::sort(parts.begin(), parts.end());
  } else if (type == AtomType::kSequentialAndLink && parts.size() > 2) {
    std::sort(parts.begin(), parts.end() - 1);
  }
  for (std::uint64_t p : parts) out = out * kMix + p;
  return out;
}

}  // namespace

std::optional<Renaming> parallelRenaming(const AtomSpace& space, Handle a, Handle b) {
  Matcher m(space);
  if (!m.match(a, b)) return std::nullopt;
  return m.renaming();
}

Handle findRenamed(const AtomSpace& space, Handle h, const Renaming& renaming) {
  if (space.isNode(h)) {
    const Handle to = imageOf(renaming, h);
    return to ? to : h;
  }
  std::vector<Handle> out;
  for (Handle o : space.outgoing(h)) {
    out.push_back(findRenamed(space, o, renaming));
    if (!out.back()) return Handle();
  }
  return space.findLink(space.type(h), out);
}

std::vector<Renaming> exclusiveRenamings(const AtomSpace& space, Handle from, Handle to,
                                         const std::vector<AnalogyFinder::Analogy>& analogies,
                                         const std::vector<Handle>& candidates, Handle source) {
  const auto base = parallelRenaming(space, from, to);
  if (!base || base->empty()) return {};
  std::unordered_set<Handle> claimed;
  for (const auto& a : analogies) {
    for (const auto& [x, y] : a.renaming) claimed.insert({x, y});
  }
  std::vector<Handle> bound;
  for (const auto& [word, image] : *base) {
    if (claimed.count(image)) return {};
    for (const auto& a : analogies) {
      if (!imageOf(a.renaming, word)) continue;
      for (const auto& [x, y] : a.renaming) {
        if (x != word && std::find(bound.begin(), bound.end(), x) == bound.end()) {
          bound.push_back(x);
        }
      }
    }
  }
  if (bound.empty()) return {};
  std::vector<Handle> free;
  for (Handle c : candidates) {
    if (!claimed.count(c) && !imageOf(*base, c) && !occursIn(space, source, c) &&
        std::find(free.begin(), free.end(), c) == free.end()) {
      free.push_back(c);
    }
  }
  // Each bound concept to a free one, no two to the same.
  std::vector<Renaming> out;
  Renaming current = *base;
  std::vector<bool> used(free.size(), false);
  const auto assign = [&](const auto& self, std::size_t i) -> void {
    if (i == bound.size()) {
      Renaming r = current;
      std::sort(r.begin(), r.end());
      out.push_back(std::move(r));
      return;
    }
    for (std::size_t j = 0; j < free.size(); ++j) {
      if (used[j]) continue;
      used[j] = true;
      current.emplace_back(bound[i], free[j]);
      self(self, i + 1);
      current.pop_back();
      used[j] = false;
    }
  };
  assign(assign, 0);
  return out;
}

std::vector<Handle> antecedentElements(const AtomSpace& space, Handle antecedent) {
  const AtomType t = space.type(antecedent);
  if (t == AtomType::kSequentialAndLink || t == AtomType::kAndLink) {
    return space.outgoing(antecedent);
  }
  return {antecedent};
}

const std::vector<AnalogyFinder::Analogy>& AnalogyFinder::analogies(
    const AtomSpace& space, const std::vector<Handle>& implications,
    const std::function<bool(Handle)>& marked) {
  bool changed = false;
  for (Handle a : implications) {
    if (!seen_.insert(a).second) continue;
    auto& same_shape = by_shape_[shapeOf(space, a)];
    const auto elements = antecedentElements(space, space.outgoing(a).front());
    for (Handle b : same_shape) {
      const auto r = parallelRenaming(space, a, b);
      if (!r || r->empty()) continue;
      // Only a renaming of what marks a case (a word heard) tells one case
      // from the other; one of objects alone is a plain variation.
      const bool of_marked = std::any_of(elements.begin(), elements.end(), [&](Handle e) {
        return marked(e) && renamesAny(space, e, *r);
      });
      if (!of_marked) continue;
      Renaming inverse;
      for (const auto& [from, to] : *r) inverse.emplace_back(to, from);
      std::sort(inverse.begin(), inverse.end());
      ++pairs_[*r];
      ++pairs_[inverse];
      changed = true;
    }
    same_shape.push_back(a);
  }
  if (changed) {
    analogies_.clear();
    for (const auto& [renaming, n] : pairs_) analogies_.push_back({renaming, n});
    std::stable_sort(analogies_.begin(), analogies_.end(),
                     [](const Analogy& x, const Analogy& y) { return x.pairs > y.pairs; });
  }
  return analogies_;
}

}  // namespace fetchworld::agent::pln
