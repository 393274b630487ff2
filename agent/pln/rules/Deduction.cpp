#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kDeduction{"DeductionRule"};

void deduce(BackwardChainer& chainer, Handle ac, std::size_t ab, std::size_t bc, Rule rule,
            Candidate& best) {
  AtomSpace& space = chainer.space();
  const auto& nodes = chainer.tree().nodes;
  const Handle a = space.outgoing(ac, 0), b = space.outgoing(nodes[ab].atom, 1),
               c = space.outgoing(ac, 1);
  const auto tv = pln::deduction(nodes[ab].tv, nodes[bc].tv, chainer.termProbability(a),
                                 chainer.termProbability(b), chainer.termProbability(c),
                                 chainer.options().rules.deduction_confidence_factor);
  if (tv) chainer.consider(best, *tv, rule, {ab, bc});
}

void byDeduction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (!(isImplication(g.type) || g.type == AtomType::kInheritanceLink) ||
      space.hasVariables(g.atom)) {
    return;
  }
  const Handle a = space.outgoing(g.atom, 0), c = space.outgoing(g.atom, 1);
  const double factor = chainer.options().rules.deduction_confidence_factor;
  // A->B known, B->C proved (so chains of any length): each B that A leads to.
  for (Handle ab : chainer.storedFrom(a, g.type)) {
    const Handle b = space.outgoing(ab, 1);
    const TruthValue& tab = chainer.tvOf(ab);
    if (b == c || b == a || !chainer.usable(ab)) continue;
    // The conclusion is no more confident than factor * cAB: no better than the best so far.
    if (best.ok &&
        chainer.score(TruthValue(1.0, factor * tab.confidence())) <= chainer.score(best.tv)) {
      continue;
    }
    const BackwardChainer::Result bc = chainer.solve(space.addLink(g.type, {b, c}), false);
    if (bc.ok) deduce(chainer, g.atom, chainer.axiomNode(ab), bc.node, kDeduction, best);
  }
}

}  // namespace fetchworld::agent::pln::rules
