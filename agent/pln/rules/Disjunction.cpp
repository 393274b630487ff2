#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kDisjunction{"SimpleORRule"};

void byDisjunction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  if (g.type != AtomType::kOrLink) return;
  std::vector<TruthValue> tvs;
  std::vector<std::size_t> premises;
  const std::vector<Handle> children = chainer.space().outgoing(g.atom);
  for (Handle child : children) {
    // Every disjunct must be known: one left out could be the one that holds.
    const BackwardChainer::Result r = chainer.solve(child, false);
    if (!r.ok) return;
    tvs.push_back(r.tv);
    premises.push_back(r.node);
  }
  chainer.consider(best, pln::disjunction(tvs), kDisjunction, std::move(premises));
}

}  // namespace fetchworld::agent::pln::rules
