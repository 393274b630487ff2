#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kSimilarity{"InheritanceToSimilarityRule"};

void bySimilarity(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (g.type != AtomType::kSimilarityLink || space.hasVariables(g.atom)) return;
  const Handle a = space.outgoing(g.atom, 0), b = space.outgoing(g.atom, 1);
  const BackwardChainer::Result ab =
      chainer.solve(space.addLink(AtomType::kInheritanceLink, {a, b}), false);
  if (!ab.ok) return;
  const BackwardChainer::Result ba =
      chainer.solve(space.addLink(AtomType::kInheritanceLink, {b, a}), false);
  if (!ba.ok) return;
  chainer.consider(best, pln::similarityFromInheritance(ab.tv, ba.tv), kSimilarity,
                   {ab.node, ba.node});
}

}  // namespace fetchworld::agent::pln::rules
