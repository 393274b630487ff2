#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

void byDeduction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (!(isImplication(g.type) || g.type == AtomType::kInheritanceLink) ||
      space.hasVariables(g.atom)) {
    return;
  }
  const Handle a = space.outgoing(g.atom, 0), c = space.outgoing(g.atom, 1);
  const TruthValue& ta = chainer.tvOf(a);
  const TruthValue& tc = chainer.tvOf(c);
  if (ta.isUnknown() || tc.isUnknown()) return;  // deduction needs the node probabilities
  for (Handle ab : space.incoming(a)) {
    if (space.type(ab) != g.type || space.outgoing(ab, 0) != a) continue;
    const Handle b = space.outgoing(ab, 1);
    if (b == c || chainer.tvOf(ab).isUnknown() || chainer.tvOf(b).isUnknown()) continue;
    const Handle bc = space.findLink(g.type, {b, c});
    if (!bc || chainer.tvOf(bc).isUnknown()) continue;
    const auto tv = pln::deduction(chainer.tvOf(ab), chainer.tvOf(bc), ta.strength(),
                                   chainer.tvOf(b).strength(), tc.strength(),
                                   chainer.options().rules.deduction_confidence_factor);
    if (tv) {
      chainer.consider(best, *tv, Rule::kDeduction, {chainer.axiomNode(ab), chainer.axiomNode(bc)});
    }
  }
}

}  // namespace fetchworld::agent::pln::rules
