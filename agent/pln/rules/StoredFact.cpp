#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

void byStoredFact(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  if ((g.is_target && chainer.options().derive_target) || g.after_action) return;
  const TruthValue& tv = chainer.tvOf(g.atom);
  if (chainer.space().hasVariables(g.atom) || tv.isUnknown()) return;
  chainer.consider(best, tv, Rule::kAxiom, {});
}

}  // namespace fetchworld::agent::pln::rules
