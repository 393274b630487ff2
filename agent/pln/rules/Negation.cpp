#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kNegation{"NOTRule"};

void byNegation(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (g.type == AtomType::kNotLink) {
    const BackwardChainer::Result r = chainer.solve(space.outgoing(g.atom, 0), false);
    if (r.ok) chainer.consider(best, pln::negation(r.tv), kNegation, {r.node});
    return;
  }
  // A from what is known of Not(A): only a stored one (proving every goal's
  // negation would double the search).
  const Handle negated = space.findLink(AtomType::kNotLink, {g.atom});
  if (!negated || chainer.tvOf(negated).isUnknown() || !chainer.usable(negated)) return;
  chainer.consider(best, pln::negation(chainer.tvOf(negated)), kNegation,
                   {chainer.axiomNode(negated)});
}

}  // namespace fetchworld::agent::pln::rules
