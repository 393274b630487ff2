#include "agent/control/PlanVariation.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "agent/pln/Unifier.h"

namespace fetchworld::agent {
namespace {

void collectNodes(const AtomSpace& space, Handle h, std::unordered_set<Handle>& out) {
  if (space.isNode(h)) {
    out.insert(h);
    return;
  }
  for (Handle o : space.outgoing(h)) collectNodes(space, o, out);
}

}  // namespace

std::vector<PlanVariation::Variant> PlanVariation::variants(AtomSpace& space, Handle implication,
                                                            const std::vector<Handle>& at_hand,
                                                            std::size_t max_tries,
                                                            std::mt19937_64& rng) const {
  std::vector<Variant> out;
  const auto& parts = space.outgoing(implication);
  if (parts.size() != 2) return out;
  const Handle antecedent = parts.front();
  std::unordered_set<Handle> named;
  collectNodes(space, antecedent, named);
  std::vector<Handle> in, out_of;
  std::unordered_set<Handle> seen;
  for (Handle h : at_hand) {
    if (seen.insert(h).second) (named.count(h) ? in : out_of).push_back(h);
  }
  for (Handle from : in) {
    for (Handle to : out_of) {
      Variant v{Handle(), {{from, to}}};
      if (tries(implication, v) >= static_cast<double>(max_tries)) continue;
      v.antecedent = pln::replaced(space, antecedent, {{from, to}});
      out.push_back(std::move(v));
    }
  }
  std::shuffle(out.begin(), out.end(), rng);
  std::stable_sort(out.begin(), out.end(), [&](const Variant& a, const Variant& b) {
    return tries(implication, a) < tries(implication, b);
  });
  return out;
}

PlanVariation::Variant PlanVariation::of(AtomSpace& space, Handle implication,
                                         pln::Renaming renaming) {
  const std::unordered_map<Handle, Handle> map(renaming.begin(), renaming.end());
  return Variant{pln::replaced(space, space.outgoing(implication).front(), map),
                 std::move(renaming)};
}

std::string PlanVariation::describe(const AtomSpace& space, const Variant& variant) {
  std::string out;
  for (const auto& [from, to] : variant.renaming) {
    out += (out.empty() ? "" : ", ") + space.name(to) + " in the place of " + space.name(from);
  }
  return out;
}

void PlanVariation::tried(Handle implication, const Variant& variant, double weight) {
  tries_[{implication, variant.renaming}] += weight;
}

void PlanVariation::outcome(Handle implication, const Variant& variant,
                            const std::vector<Handle>& given, bool brought) {
  const auto key = std::pair(implication, given);
  if (brought) {
    confirmed_[key] = variant.renaming;
  } else if (auto it = confirmed_.find(key);
             it != confirmed_.end() && it->second == variant.renaming) {
    confirmed_.erase(it);
  }
}

std::optional<PlanVariation::Variant> PlanVariation::confirmed(
    AtomSpace& space, Handle implication, const std::vector<Handle>& given) const {
  const auto it = confirmed_.find(std::pair(implication, given));
  if (it == confirmed_.end()) return std::nullopt;
  return of(space, implication, it->second);
}

double PlanVariation::tries(Handle implication, const Variant& variant) const {
  const auto it = tries_.find({implication, variant.renaming});
  return it == tries_.end() ? 0.0 : it->second;
}

}  // namespace fetchworld::agent
