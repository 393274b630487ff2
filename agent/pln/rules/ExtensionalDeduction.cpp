#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

void extensionalDeduction(BackwardChainer& chainer, Handle xc, Handle xb, AtomType via, Rule rule,
                          Candidate& best) {
  AtomSpace& space = chainer.space();
  const bool member = space.type(xc) == AtomType::kMemberLink;
  // Member(x, B) is x -> B; Evaluation(P, x) is x -> P.
  const Handle x = space.outgoing(xc, member ? 0 : 1);
  const Handle b = space.outgoing(xb, member ? 1 : 0), c = space.outgoing(xc, member ? 1 : 0);
  const BackwardChainer::Result bc = chainer.solve(space.addLink(via, {b, c}), false);
  if (!bc.ok) return;
  const double factor = chainer.options().rules.deduction_confidence_factor;
  // The deduction strength formula, with x as the first term (PLN book,
  // ch. 10: confidence 0.9 * 0.9 * min(cxB, cBC)).
  const auto tv =
      pln::deduction(chainer.tvOf(xb), bc.tv, chainer.termProbability(x),
                     chainer.termProbability(b), chainer.termProbability(c), factor * factor);
  if (tv) chainer.consider(best, *tv, rule, {chainer.axiomNode(xb), bc.node});
}

}  // namespace fetchworld::agent::pln::rules
