#include <span>

#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kException{"ExceptionRule"};

std::optional<std::size_t> exception(BackwardChainer& chainer, Handle l) {
  AtomSpace& space = chainer.space();
  const std::size_t general = chainer.axiomNode(l);
  const Handle antecedent = space.outgoing(l, 0), consequent = space.outgoing(l, 1);
  const AtomType type = space.type(l);
  std::span<const Handle> parts(&antecedent, 1);
  if (space.type(antecedent) == AtomType::kSequentialAndLink) parts = space.outgoing(antecedent);
  const ImplicationIndex::Specialisations& index = chainer.index().specialisations(consequent);
  const auto found = index.find(parts);
  if (found == index.end()) return general;
  std::size_t best = general;
  // Each implication whose antecedent is `parts` in order with one extra condition.
  for (const auto& [s, extra] : found->second) {
    if (s == l || space.type(s) != type) continue;
    // (Not what an action leaves as it was: those cases are not among the first's.)
    if (extra == consequent) continue;
    const TruthValue& holds = chainer.tvOf(extra);
    if (!holds.isUnknown() && holds.strength() >= 0.5) continue;
    const std::size_t specific = chainer.axiomNode(s);
    const auto& nodes = chainer.tree().nodes;
    const TruthValue tv = remainder(nodes[general].tv, nodes[specific].tv);
    // All its evidence had the condition: none speaks for the present case.
    if (tv.isUnknown()) return std::nullopt;
    if (tv.strength() >= nodes[best].tv.strength()) continue;
    best = chainer.addNode(l, tv, kException, {general, specific});
  }
  return best;
}

}  // namespace fetchworld::agent::pln::rules
