#include <algorithm>

#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kRewriting{"RewritingRule"};

void throughImplication(BackwardChainer& chainer, std::size_t implication_node, Handle antecedent,
                        Candidate& best) {
  const BackwardChainer::Result a = chainer.solve(antecedent, false);
  if (!a.ok) return;
  const TruthValue itv = chainer.tree().nodes[implication_node].tv;
  const RuleParameters& p = chainer.options().rules;
  const bool crisp = itv.strength() >= 1.0 && itv.confidence() >= p.crisp_confidence;
  if (crisp) {
    chainer.consider(best, rewriting(a.tv), kRewriting, {implication_node, a.node});
  } else {
    chainer.consider(best, pln::modusPonens(itv, a.tv, p.modus_ponens_default), Rule::kModusPonens,
                     {implication_node, a.node});
  }
}

void byModusPonens(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  // One that cannot beat the best proof so far, whatever its antecedent's
  // proof, is not explored (branch and bound).
  struct Option {
    std::size_t node;
    Handle antecedent;
    double bound;
  };
  AtomSpace& space = chainer.space();
  std::vector<Option> options;
  // (By position, not iterator: implicationNode reads the index, which may grow meanwhile.)
  const std::vector<Handle>& implications = chainer.index().implicationsTo(g.atom);
  for (std::size_t i = 0, n = implications.size(); i < n; ++i) {
    const Handle l = implications[i];
    if (chainer.tvOf(l).isUnknown()) continue;
    // What needs the goal already (what an action leaves as it was) brings nothing about.
    const Handle antecedent = space.outgoing(l, 0);
    const auto& parts = space.outgoing(antecedent);
    if (isConjunction(space.type(antecedent)) &&
        std::find(parts.begin(), parts.end(), g.atom) != parts.end()) {
      continue;
    }
    if (const auto node = chainer.implicationNode(l)) {
      options.push_back({*node, antecedent, chainer.bestThrough(chainer.tree().nodes[*node].tv)});
    }
  }
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.bound > b.bound; });
  for (const Option& o : options) {
    if (best.ok && o.bound <= chainer.score(best.tv)) break;
    throughImplication(chainer, o.node, o.antecedent, best);
  }
}

}  // namespace fetchworld::agent::pln::rules
