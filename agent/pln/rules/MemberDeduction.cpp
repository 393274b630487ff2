#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kMemberDeduction{"MemberDeductionRule"};

void byMemberDeduction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (g.type != AtomType::kMemberLink || space.hasVariables(g.atom)) return;
  const Handle x = space.outgoing(g.atom, 0), c = space.outgoing(g.atom, 1);
  for (Handle xb : chainer.storedFrom(x, AtomType::kMemberLink)) {
    if (space.outgoing(xb, 1) == c || !chainer.usable(xb)) continue;
    extensionalDeduction(chainer, g.atom, xb, AtomType::kInheritanceLink, kMemberDeduction, best);
  }
}

}  // namespace fetchworld::agent::pln::rules
