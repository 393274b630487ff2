#include "agent/pln/Formulas.h"
#include "agent/pln/Unifier.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kCrispUnification{"CrispUnificationRule"};

void byCrispUnification(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  for (Handle q : chainer.quantifiedFacts()) {
    Bindings b;
    if (space.type(q) == g.type && unify(space, q, g.atom, b)) {
      chainer.consider(best, pln::crispUnification(chainer.tvOf(q)), kCrispUnification,
                       {chainer.axiomNode(q)});
    }
  }
}

void byQuantifiedModusPonens(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  for (Handle l : chainer.quantifiedImplications()) {
    Bindings b;
    if (!unify(space, space.outgoing(l, 1), g.atom, b)) continue;
    const Handle instance = substitute(space, l, b);
    const std::size_t node = chainer.addNode(instance, pln::crispUnification(chainer.tvOf(l)),
                                             kCrispUnification, {chainer.axiomNode(l)});
    throughImplication(chainer, node, space.outgoing(instance, 0), best);
  }
}

}  // namespace fetchworld::agent::pln::rules
