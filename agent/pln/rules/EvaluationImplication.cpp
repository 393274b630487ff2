#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kEvaluationImplication{"EvaluationImplicationRule"};

void byEvaluationImplication(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (g.type != AtomType::kEvaluationLink || space.outgoing(g.atom).size() != 2 ||
      space.hasVariables(g.atom)) {
    return;
  }
  const Handle q = space.outgoing(g.atom, 0), x = space.outgoing(g.atom, 1);
  for (Handle px : chainer.storedTo(x, AtomType::kEvaluationLink)) {
    if (space.outgoing(px, 0) == q || !chainer.usable(px)) continue;
    extensionalDeduction(chainer, g.atom, px, AtomType::kImplicationLink, kEvaluationImplication,
                         best);
  }
}

}  // namespace fetchworld::agent::pln::rules
